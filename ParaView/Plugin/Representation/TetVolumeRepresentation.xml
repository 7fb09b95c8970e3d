<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="TetVolumeRepresentation"
                         class="vtkTetVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIUnstructuredGridVolumeRepresentationProxy"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>
        ParaView's Volume representation of unstructured grids with the
        TetVolume GPU mappers: an exact ray caster that walks from tet to tet
        and an exact cell projection, both integrating a pre-integrated
        transfer function per tet.
      </Documentation>
      <StringVectorProperty name="TetVolumeMapper"
                            label="TetVolume Mapper"
                            command="SetTetVolumeMapper"
                            number_of_elements="1"
                            default_values="TetVolume ray cast">
        <StringListDomain name="list">
          <String value="TetVolume ray cast" />
          <String value="TetVolume cell projection" />
        </StringListDomain>
        <Documentation>
          TetVolume ray cast: walks each ray from tet to tet (exact, fastest
          for most views). TetVolume cell projection: draws the tets sorted
          back to front (MPVONC).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TetVolumeBlendMode"
                         label="Blend Mode"
                         command="SetTetBlendMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Composite" />
          <Entry value="1" text="Maximum Intensity" />
        </EnumerationDomain>
        <Documentation>Emission-absorption compositing or the maximum of the scalar along each ray.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TetVolumeOpacityConvention"
                         label="Opacity Convention"
                         command="SetTetOpacityConvention"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Unstructured Grid" />
          <Entry value="1" text="GPU Ray Cast" />
        </EnumerationDomain>
        <Documentation>
          Unstructured Grid: the opacity divided by the Scalar Opacity Unit
          Distance is the attenuation coefficient (as ParaView's Projected
          tetra). GPU Ray Cast: the opacity is what accumulates over one unit
          distance (as the image-data volume mapper).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TetVolumeShade"
                         label="Shade"
                         command="SetTetShade"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Light the volume (Blinn-Phong, each tet's scalar gradient as the
          normal, under the view's lights), exactly; point scalars,
          composite blending.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TetVolumeAmbient"
                            label="Ambient"
                            command="SetTetAmbient"
                            number_of_elements="1"
                            default_values="0.1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Shading: ambient coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetVolumeDiffuse"
                            label="Diffuse"
                            command="SetTetDiffuse"
                            number_of_elements="1"
                            default_values="0.7"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Shading: diffuse coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetVolumeSpecular"
                            label="Specular"
                            command="SetTetSpecular"
                            number_of_elements="1"
                            default_values="0.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Shading: specular coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetVolumeSpecularPower"
                            label="Specular Power"
                            command="SetTetSpecularPower"
                            number_of_elements="1"
                            default_values="10"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="128" />
        <Documentation>Shading: specular exponent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetVolumeOpacityThreshold"
                            label="Opacity Threshold"
                            command="SetTetOpacityThreshold"
                            number_of_elements="1"
                            default_values="0.99"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Ray caster: opacity at which a ray stops. 1 integrates every ray to
          the end; with several ranks, each rank stops its own part of the ray.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TetVolumeMaximumPeels"
                         label="Maximum Peels"
                         command="SetTetMaximumPeels"
                         number_of_elements="1"
                         default_values="256"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="4096" />
        <Documentation>Ray caster: most re-entries of a ray into a non-convex mesh per frame.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TetVolumeMaximumStepsPerRay"
                         label="Maximum Steps Per Ray"
                         command="SetTetMaximumStepsPerRay"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Ray caster: most tets one ray visits in one pass; 0 picks max(4096, 64 n^(1/3)).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TetVolumeMergeDuplicatePoints"
                         label="Merge Duplicate Points"
                         command="SetTetMergeDuplicatePoints"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Join tets across coincident points (seams of multi-block meshes).</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the TetVolume representation type.</Documentation>
      <RepresentationType subproxy="TetVolumeRepresentation" text="TetVolume" />
      <SubProxy>
        <Proxy name="TetVolumeRepresentation"
               proxygroup="representations"
               proxyname="TetVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="TetVolume">
            <Property name="TetVolumeMapper" />
            <Property name="TetVolumeBlendMode" />
            <Property name="TetVolumeOpacityConvention" />
            <Property name="TetVolumeOpacityThreshold" />
            <Property name="TetVolumeMaximumPeels" />
            <Property name="TetVolumeMaximumStepsPerRay" />
            <Property name="TetVolumeMergeDuplicatePoints" />
            <Property name="TetVolumeShade" />
            <Property name="TetVolumeAmbient" />
            <Property name="TetVolumeDiffuse" />
            <Property name="TetVolumeSpecular" />
            <Property name="TetVolumeSpecularPower" />
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
