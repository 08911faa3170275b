// Offscreen pictures of a remesh: non-manifold faces in red (the paper's Fig. 1).
#include "kcvt_cli.h"

#include "kcvt/names.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace kcvtcli
{
void CheckCanRender(const std::string& png)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw CliError(png +
      ": rendering needs an X display; run kcvt under xvfb-run (package xvfb), "
      "e.g. xvfb-run -a kcvt remesh ... --png " +
      png);
  }
}

void RenderToPNG(vtkPolyData* surface, const std::string& png, const std::string& title)
{
  CheckCanRender(png);
  vtkNew<vtkPolyData> shown;
  shown->ShallowCopy(surface);
  vtkDataArray* bad = surface->GetCellData()->GetArray(kcvt::names::NonManifold);
  vtkDataArray* seg = surface->GetCellData()->GetArray(kcvt::names::SegmentId);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(surface->GetNumberOfCells());
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    unsigned char rgb[3] = { 200, 200, 200 };
    if (bad && bad->GetTuple1(c) != 0)
    {
      rgb[0] = 230;
      rgb[1] = 25;
      rgb[2] = 25;
    }
    else if (seg && seg->GetRange()[1] > 0)
    {
      // Pastel colours by segment, a fixed golden-ratio walk around the hue circle.
      const double h = std::fmod(0.13 + 0.618034 * seg->GetTuple1(c), 1.0) * 6.0;
      const int i = static_cast<int>(h);
      const double f = h - i, lo = 0.55, hi = 0.92, up = lo + (hi - lo) * f,
                   dn = hi - (hi - lo) * f;
      const double table[6][3] = { { hi, up, lo },
        { dn, hi, lo },
        { lo, hi, up },
        { lo, dn, hi },
        { up, lo, hi },
        { hi, lo, dn } };
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] = static_cast<unsigned char>(255 * table[i % 6][k]);
      }
    }
    colors->SetTypedTuple(c, rgb);
  }
  shown->GetCellData()->SetScalars(colors);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.25, 0.3);
  actor->GetProperty()->SetLineWidth(0.5);
  vtkNew<vtkTextActor> text;
  text->SetInput(title.c_str());
  text->GetTextProperty()->SetFontSize(22);
  text->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  text->SetDisplayPosition(12, 12);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor2D(text);
  renderer->SetBackground(1, 1, 1);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(35);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1200, 900);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  const std::string tmp = png + ".partial.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(tmp.c_str());
  writer->Write();
  const std::string err = TakeVTKError();
  if (!err.empty() || std::rename(tmp.c_str(), png.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    throw CliError(png + ": cannot write the picture" + (err.empty() ? "" : " (" + err + ")"));
  }
}
}
