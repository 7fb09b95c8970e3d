/**
 * @class   vtkTetHeadlessWindowFactory
 * @brief   Makes vtkRenderWindow::New() return a vtkTetHeadlessRenderWindow
 *          when no X display is reachable.
 *
 * Installed by the module's auto-initialization (the module implements
 * VTK::RenderingCore), so any program or Python session that loads the
 * module gets it.  TETVOLUME_HEADLESS decides: unset, the headless window
 * replaces the X one only when DISPLAY is unset or its server cannot be
 * opened; egl, osmesa or auto, always (with that platform); off, never.
 */

#ifndef vtkTetHeadlessWindowFactory_h
#define vtkTetHeadlessWindowFactory_h

#include "vtkObjectFactory.h"
#include "vtkRenderingTetVolumeModule.h" // For export macro

class VTKRENDERINGTETVOLUME_EXPORT vtkTetHeadlessWindowFactory : public vtkObjectFactory
{
public:
  static vtkTetHeadlessWindowFactory* New();
  vtkTypeMacro(vtkTetHeadlessWindowFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /** Whether this process should get the headless window (decided once). */
  static bool IsHeadlessWanted();

protected:
  vtkTetHeadlessWindowFactory();
  ~vtkTetHeadlessWindowFactory() override = default;

private:
  vtkTetHeadlessWindowFactory(const vtkTetHeadlessWindowFactory&) = delete;
  void operator=(const vtkTetHeadlessWindowFactory&) = delete;
};

#endif
