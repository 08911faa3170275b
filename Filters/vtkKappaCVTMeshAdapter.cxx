#include "vtkKappaCVTMeshAdapter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <sstream>

vtkKappaCVTMeshAdapter::Conversion vtkKappaCVTMeshAdapter::ToTriangleMesh(vtkPolyData* input,
  kcvt::TriangleMesh& mesh)
{
  Conversion result;
  mesh = kcvt::TriangleMesh{};
  if (!input)
  {
    result.Error = "no input";
    return result;
  }
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.points.resize(static_cast<std::size_t>(np));
  double p[3];
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, p);
    mesh.points[static_cast<std::size_t>(i)] = { p[0], p[1], p[2] };
  }
  result.IgnoredVerts = input->GetNumberOfVerts();
  result.IgnoredLines = input->GetNumberOfLines();
  if (input->GetNumberOfStrips() > 0)
  {
    std::ostringstream s;
    s << "the input has " << input->GetNumberOfStrips()
      << " triangle strips; apply a Triangulate filter (vtkTriangleFilter) first";
    result.Error = s.str();
    return result;
  }
  vtkCellArray* polys = input->GetPolys();
  mesh.triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkIdType nonTriangles = 0;
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      ++nonTriangles;
      continue;
    }
    mesh.triangles.push_back({ static_cast<std::uint32_t>(ids[0]),
      static_cast<std::uint32_t>(ids[1]),
      static_cast<std::uint32_t>(ids[2]) });
  }
  if (nonTriangles > 0)
  {
    std::ostringstream s;
    s << "the input has " << nonTriangles
      << " polygons that are not triangles; apply a Triangulate filter (vtkTriangleFilter) first";
    result.Error = s.str();
  }
  return result;
}

void vtkKappaCVTMeshAdapter::ToPolyData(const kcvt::TriangleMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_vertices()));
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i)
  {
    const kcvt::Vec3& q = mesh.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), q.x, q.y, q.z);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(
    static_cast<vtkIdType>(mesh.n_faces()), 3 * static_cast<vtkIdType>(mesh.n_faces()));
  for (const kcvt::Triangle& t : mesh.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
}
