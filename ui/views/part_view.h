// The 3D view of the loaded part (VTK inside, hidden behind a pimpl so this header stays VTK-free).
#pragma once

#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>
#include <memory>

#include "core/mesh/mesh.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

/// Shows one part with a calm grey-blue metallic look on a grey gradient, an axes orientation marker
/// (bottom left) and a scale bar (bottom right). Everything inside is in millimetres.
/// GUI thread only, except prepare(), which any thread may call.
class PartView : public QWidget {
  Q_OBJECT

 public:
  /// Render-ready geometry (VTK poly data with split normals, in mm). Opaque; immutable once built.
  class Prepared;

  /// Converts `mesh` (metres) into render-ready geometry. Pure and thread-safe: call it on a worker thread so
  /// the GUI thread never computes. An empty mesh gives an empty (but valid) result.
  static std::shared_ptr<const Prepared> prepare(const core::Mesh& mesh);

  /// The OpenGL format VTK needs. Call QSurfaceFormat::setDefaultFormat(PartView::defaultSurfaceFormat())
  /// before constructing the QApplication (the app's main() and the UI test do).
  static QSurfaceFormat defaultSurfaceFormat();

  explicit PartView(QWidget* parent = nullptr);
  ~PartView() override;

  /// Replaces the shown part and resets the camera to an isometric view of it. `label` is only remembered.
  void showPart(std::shared_ptr<const Prepared> part, const QString& label);
  /// Removes the part and shows the placeholder text again.
  void clearPart();
  bool hasPart() const;
  QString partLabel() const;

  /// Frames the whole part (isometric, from the front-right-top).
  void resetCamera();

  /// Text shown while no part is loaded.
  void setPlaceholderText(const QString& text);

  /// Renders now and returns the view as the user sees it (device pixels).
  QImage grabFramebuffer();

  /// The QVTKOpenGLNativeWidget inside (for tests and focus handling).
  QWidget* renderWidget() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace ui
}  // namespace specscan
