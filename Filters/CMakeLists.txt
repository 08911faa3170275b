set(classes
  vtkCurvatureDominantSegmentation
  vtkJetFittingCurvature
  vtkKappaCVTRemesher
  vtkLFSEstimate
  vtkKappaCVTOFFReader
  vtkKappaCVTOFFWriter
  vtkRemeshQuality
  vtkRestrictedCVT
  vtkSegmentStitcher)

set(private_classes
  vtkKappaCVTAttributeTransfer
  vtkKappaCVTInputMesh
  vtkKappaCVTMeshAdapter)

vtk_module_add_module(KappaCVT::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS vtkKappaCVTArrayNames.h
  PRIVATE_HEADERS vtkKappaCVTFilterHelpers.h
  PRIVATE_CLASSES ${private_classes})
# Core is public: vtkKappaCVTArrayNames.h takes the names from kcvt/names.h (one list for
# Core, the filters and the CLI). Core's own dependencies (CGAL, Eigen, TBB) stay private.
vtk_module_link(KappaCVT::Filters PUBLIC KappaCVT::Core)
