<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkKappaCVTOFFReader" label="OFF Reader">
      <Documentation short_help="Reads .off surface meshes."
                     long_help="Reads ASCII Object File Format (.off) surfaces, such as the CGAL sample meshes.">
        ASCII OFF with optional comments. Polygons with more than three corners are
        fan-triangulated (a warning says how many). COFF, NOFF and binary OFF are errors.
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
