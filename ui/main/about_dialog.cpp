#include "ui/main/about_dialog.h"

#include <vtkVersion.h>
#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QTextDocument>
#include <QVBoxLayout>

#include "core/version.h"

// Nested form on purpose: Qt 5 lupdate does not understand "namespace a::b {" and would lose tr() contexts.
namespace specscan {
namespace ui {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("aboutDialog"));
  setWindowTitle(tr("About SpecScan"));

  auto* icon = new QLabel(this);
  icon->setPixmap(QIcon(QStringLiteral(":/icons/specscan.svg")).pixmap(72, 72));
  icon->setAlignment(Qt::AlignTop);

  QStringList libraries;
  for (const QString& line : QString::fromUtf8(core::coreLibraryVersions()).split(QLatin1Char('\n'))) {
    if (!line.trimmed().isEmpty()) libraries << line.trimmed().toHtmlEscaped();
  }
  libraries
      << QStringLiteral("Qt %1 (%2)").arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR))
      << QStringLiteral("VTK %1").arg(QString::fromLatin1(vtkVersion::GetVTKVersion()));

  const QString html =
      QStringLiteral("<h2>SpecScan %1</h2>").arg(QString::fromLatin1(core::versionString())) +
      QStringLiteral("<p>%1</p>").arg(tr("Robotic line-scan inspection of glossy free-form parts.")) +
      QStringLiteral("<p><b>%1</b> %2</p>")
          .arg(tr("Build:"), QString::fromUtf8(core::buildDescription()).toHtmlEscaped()) +
      QStringLiteral("<p><b>%1</b><br>%2</p>").arg(tr("Libraries:"), libraries.join(QStringLiteral("<br>"))) +
      QStringLiteral("<p><b>%1</b> %2</p>")
          .arg(tr("License:"), tr("Copyright 2026 the SpecScan developers. Proprietary software, all rights "
                                  "reserved (see LICENSE); the libraries above keep their own licenses.")) +
      QStringLiteral("<p><b>%1</b><br>%2</p>")
          .arg(tr("Data credits:"),
               tr("YCB mustard bottle (demo:ycb-bottle) from the YCB Object and Model Set, CC BY 4.0"));

  auto* text = new QTextBrowser(this);
  text->setObjectName(QStringLiteral("aboutText"));
  text->setOpenExternalLinks(true);
  text->setHtml(html);
  text->setMinimumSize(460, 320);
  plainText_ = text->toPlainText();

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* copy = buttons->addButton(tr("Copy to Clipboard"), QDialogButtonBox::ActionRole);
  connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(plainText_); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* top = new QHBoxLayout;
  top->addWidget(icon);
  top->addWidget(text, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(buttons);
}

}  // namespace ui
}  // namespace specscan
