paraview_add_plugin(KappaCVT
  VERSION "${PROJECT_VERSION}"
  MODULES KappaCVT::Filters
  SERVER_MANAGER_XML
    OFFReader.xml
    RemeshQuality.xml)
