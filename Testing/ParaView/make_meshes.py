"""Write the test meshes as .vtu (tets only, the module's test datasets:
LOX post and Blunt Fin, tetrahedralized as the module's tests do), so that
ParaView and the reference read the very same cells.

python make_meshes.py DATA_DIR OUT_DIR
"""
import os
import sys

from tetvolume.bench import scenes
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter


def main():
    data_dir, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for name in sys.argv[3:] or ("lox", "bluntfin"):
        path = os.path.join(out, name + ".vtu")
        if os.path.exists(path):
            continue
        data = scenes.load_dataset(data_dir, name)
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetInputData(data)
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.SetFileName(path + ".tmp")
        writer.Write()
        os.replace(path + ".tmp", path)
        print(name, data.GetNumberOfCells(), "tets,", data.GetPointData().GetScalars().GetName())


if __name__ == "__main__":
    main()
