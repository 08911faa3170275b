<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkKappaCVTOFFReader" label="OFF Reader">
      <Documentation short_help="Reads .off surface meshes."
                     long_help="Reads Object File Format (.off) surfaces of every variant, such as the CGAL sample meshes.">
        The OFF family: [ST][C][N][4][n]OFF headers (texture coordinates, vertex colours,
        normals, homogeneous coordinates, dimension 2 or 3), ASCII with # comments or
        OFF BINARY. Vertex colours become the point array Colors (unsigned char RGB or RGBA);
        normals, texture coordinates and face colours are skipped. Polygons with more than
        three corners are fan-triangulated (a warning says how many). A header that claims
        more vertices or faces than the file can hold is an error.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (KappaCVT)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
