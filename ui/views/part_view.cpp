#include "ui/views/part_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLightKit.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>

#include <algorithm>
#include <cmath>

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

class PartView::Prepared {
 public:
  vtkSmartPointer<vtkPolyData> polyData;  // mm, with point normals split at sharp edges
};

namespace {

constexpr double kMmPerMetre = 1000.0;
// Normals are split across edges sharper than this so flanges and mounting faces keep crisp edges.
constexpr double kFeatureAngleDeg = 35.0;

void styleAxisCaption(vtkCaptionActor2D* caption, double r, double g, double b) {
  vtkTextProperty* text = caption->GetCaptionTextProperty();
  text->SetColor(r, g, b);
  text->SetFontSize(14);
  text->BoldOn();
  text->ItalicOff();
  text->ShadowOff();
  caption->GetTextActor()->SetTextScaleModeToNone();
}

}  // namespace

struct PartView::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  QLabel* placeholder = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkOrientationMarkerWidget> marker;
  vtkNew<vtkPolyData> scaleBarGeometry;
  vtkNew<vtkActor2D> scaleBar;
  vtkNew<vtkTextActor> scaleText;
  vtkNew<vtkCallbackCommand> startCallback;
  std::shared_ptr<const Prepared> part;
  QString label;

  static void onRenderStart(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<Impl*>(clientData)->updateScaleBar();
  }

  // The scale bar shows a round length at the focal plane, about a sixth of the view wide.
  void updateScaleBar() {
    const int* size = renderer->GetSize();
    const bool visible = part && size[0] > 0 && size[1] > 0;
    scaleBar->SetVisibility(visible);
    scaleText->SetVisibility(visible);
    if (!visible) return;
    vtkCamera* camera = renderer->GetActiveCamera();
    const double height = size[1];
    const double mmPerPixel = camera->GetParallelProjection()
                                  ? 2.0 * camera->GetParallelScale() / height
                                  : 2.0 * camera->GetDistance() *
                                        std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0) /
                                        height;
    if (!(mmPerPixel > 0.0) || !std::isfinite(mmPerPixel)) {
      scaleBar->SetVisibility(false);
      scaleText->SetVisibility(false);
      return;
    }
    const double dpr = widget ? widget->devicePixelRatioF() : 1.0;
    const double targetPx = std::clamp(size[0] / 6.0, 60.0 * dpr, 220.0 * dpr);
    const double raw = targetPx * mmPerPixel;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / decade;
    const double nice = (f >= 5.0 ? 5.0 : f >= 2.0 ? 2.0 : 1.0) * decade;
    const double lengthPx = nice / mmPerPixel;

    const double right = size[0] - 24.0 * dpr;
    const double left = right - lengthPx;
    const double y = 22.0 * dpr;
    const double tick = 5.0 * dpr;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(left, y, 0);
    points->InsertNextPoint(right, y, 0);
    points->InsertNextPoint(left, y - tick, 0);
    points->InsertNextPoint(left, y + tick, 0);
    points->InsertNextPoint(right, y - tick, 0);
    points->InsertNextPoint(right, y + tick, 0);
    vtkNew<vtkCellArray> lines;
    const vtkIdType segments[3][2] = {{0, 1}, {2, 3}, {4, 5}};
    for (const auto& s : segments) lines->InsertNextCell(2, s);
    scaleBarGeometry->SetPoints(points);
    scaleBarGeometry->SetLines(lines);
    scaleBarGeometry->Modified();

    const QLocale locale;
    const int decimals = nice >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(nice)));
    const QString text = PartView::tr("%1 mm").arg(locale.toString(nice, 'f', decimals));
    scaleText->SetInput(text.toUtf8().constData());
    scaleText->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
    scaleText->SetDisplayPosition(static_cast<int>((left + right) / 2.0),
                                  static_cast<int>(y + tick + 3 * dpr));
  }

  void render() {
    if (widget) widget->renderWindow()->Render();
  }
};

std::shared_ptr<const PartView::Prepared> PartView::prepare(const core::Mesh& mesh) {
  auto prepared = std::make_shared<Prepared>();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.vertices[i] * kMmPerMetre;
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                       static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const vtkIdType ids[3] = {t.x(), t.y(), t.z()};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> raw;
  raw->SetPoints(points);
  raw->SetPolys(polys);

  // The core already orients triangles outwards; only split normals at feature edges, never flip.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(raw);
  normals->SetFeatureAngle(kFeatureAngleDeg);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  prepared->polyData = vtkSmartPointer<vtkPolyData>::New();
  prepared->polyData->ShallowCopy(normals->GetOutput());
  return prepared;
}

QSurfaceFormat PartView::defaultSurfaceFormat() {
  return QVTKOpenGLNativeWidget::defaultFormat();
}

PartView::PartView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
  setObjectName(QStringLiteral("partView"));
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->widget = new QVTKOpenGLNativeWidget(this);
  d_->widget->setObjectName(QStringLiteral("partRenderWidget"));
  d_->widget->setRenderWindow(d_->window);
  d_->window->AddRenderer(d_->renderer);
  layout->addWidget(d_->widget, 0, 0);

  // Qt, not VTK, draws the placeholder: VTK's built-in font has no CJK glyphs.
  d_->placeholder = new QLabel(this);
  d_->placeholder->setObjectName(QStringLiteral("partPlaceholder"));
  d_->placeholder->setAlignment(Qt::AlignCenter);
  d_->placeholder->setWordWrap(true);
  d_->placeholder->setMinimumWidth(520);  // without it the grid cell squeezes the text into a narrow column
  d_->placeholder->setAttribute(Qt::WA_TransparentForMouseEvents);
  d_->placeholder->setStyleSheet(
      QStringLiteral("QLabel { color: #f2f3f5; font-size: 12pt; background: transparent; }"));
  layout->addWidget(d_->placeholder, 0, 0, Qt::AlignCenter);
  setPlaceholderText(
      tr("No part loaded.\nOpen a mesh or CAD file with File \u25B8 Open\u2026, pick a demo part, "
         "or drop a file here."));

  vtkRenderer* r = d_->renderer;
  r->GradientBackgroundOn();
  r->SetBackground(0.29, 0.31, 0.34);   // bottom
  r->SetBackground2(0.73, 0.75, 0.78);  // top
  vtkNew<vtkLightKit> lights;
  lights->SetKeyLightIntensity(0.85);
  lights->AddLightsToRenderer(r);

  d_->mapper->ScalarVisibilityOff();
  d_->actor->SetMapper(d_->mapper);
  vtkProperty* prop = d_->actor->GetProperty();
  prop->SetInterpolationToPhong();
  prop->SetColor(0.56, 0.64, 0.75);
  prop->SetAmbient(0.10);
  prop->SetDiffuse(0.78);
  prop->SetSpecular(0.55);
  prop->SetSpecularPower(40.0);
  prop->SetSpecularColor(1.0, 1.0, 1.0);
  d_->actor->SetVisibility(false);
  r->AddActor(d_->actor);

  vtkNew<vtkPolyDataMapper2D> barMapper;
  barMapper->SetInputData(d_->scaleBarGeometry);
  d_->scaleBar->SetMapper(barMapper);
  d_->scaleBar->GetProperty()->SetColor(0.96, 0.96, 0.97);
  d_->scaleBar->GetProperty()->SetLineWidth(2.0F);
  d_->scaleBar->SetVisibility(false);
  r->AddActor2D(d_->scaleBar);
  vtkTextProperty* text = d_->scaleText->GetTextProperty();
  text->SetColor(0.96, 0.96, 0.97);
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToBottom();
  text->ShadowOff();
  d_->scaleText->SetVisibility(false);
  r->AddActor2D(d_->scaleText);
  d_->startCallback->SetClientData(d_.get());
  d_->startCallback->SetCallback(&Impl::onRenderStart);
  r->AddObserver(vtkCommand::StartEvent, d_->startCallback);

  vtkRenderWindowInteractor* interactor = d_->widget->interactor();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);

  d_->axes->SetShaftTypeToCylinder();
  d_->axes->SetCylinderRadius(0.03);
  d_->axes->SetConeRadius(0.35);
  d_->axes->SetTotalLength(1.0, 1.0, 1.0);
  styleAxisCaption(d_->axes->GetXAxisCaptionActor2D(), 0.95, 0.45, 0.42);
  styleAxisCaption(d_->axes->GetYAxisCaptionActor2D(), 0.50, 0.85, 0.50);
  styleAxisCaption(d_->axes->GetZAxisCaptionActor2D(), 0.50, 0.65, 0.98);
  d_->marker->SetOrientationMarker(d_->axes);
  d_->marker->SetInteractor(interactor);
  d_->marker->SetViewport(0.0, 0.0, 0.14, 0.2);
  d_->marker->SetEnabled(1);
  d_->marker->InteractiveOff();
  resetCamera();
}

PartView::~PartView() {
  // The observer holds a raw pointer to Impl; detach it before Impl goes.
  d_->renderer->RemoveObserver(d_->startCallback);
  d_->marker->SetEnabled(0);
}

void PartView::showPart(std::shared_ptr<const Prepared> part, const QString& label) {
  d_->part = std::move(part);
  d_->label = label;
  d_->mapper->SetInputData(d_->part ? d_->part->polyData.Get() : nullptr);
  d_->actor->SetVisibility(d_->part != nullptr);
  d_->placeholder->setVisible(d_->part == nullptr);
  resetCamera();
}

void PartView::clearPart() {
  showPart(nullptr, QString());
}

bool PartView::hasPart() const {
  return d_->part != nullptr;
}

QString PartView::partLabel() const {
  return d_->label;
}

void PartView::resetCamera() {
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  double bounds[6] = {-50, 50, -50, 50, -50, 50};
  if (d_->part && d_->part->polyData->GetNumberOfPoints() > 0) d_->part->polyData->GetBounds(bounds);
  const double center[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                            (bounds[4] + bounds[5]) / 2};
  // Front-right-top isometric view with z up: how a part usually sits on the fixture.
  const double direction[3] = {0.55, -1.0, 0.75};
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + direction[0], center[1] + direction[1], center[2] + direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  d_->renderer->ResetCamera(bounds);
  camera->Zoom(1.15);
  d_->renderer->ResetCameraClippingRange(bounds);
  d_->render();
  d_->widget->update();
}

void PartView::setPlaceholderText(const QString& text) {
  d_->placeholder->setText(text);
}

QImage PartView::grabFramebuffer() {
  return d_->widget->grabFramebuffer();
}

QWidget* PartView::renderWidget() const {
  return d_->widget;
}

void PartView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    setPlaceholderText(
        tr("No part loaded.\nOpen a mesh or CAD file with File \u25B8 Open\u2026, pick a demo part, "
           "or drop a file here."));
    d_->widget->update();
  }
  QWidget::changeEvent(event);
}

}  // namespace ui
}  // namespace specscan
