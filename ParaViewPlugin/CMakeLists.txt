paraview_add_plugin(KappaCVT
  VERSION "${PROJECT_VERSION}"
  MODULES KappaCVT::Filters
  SERVER_MANAGER_XML
    CurvatureDominantSegmentation.xml
    JetFittingCurvature.xml
    KappaCVTRemesher.xml
    LFSEstimate.xml
    OFFReader.xml
    RemeshQuality.xml
    RestrictedCVT.xml
    SegmentStitcher.xml)
