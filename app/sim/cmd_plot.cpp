// vsa-sim plot STUDY.json --out fig.png|svg|pdf [--set key=value]... [--width W] [--height H]
// Renders a study in its figure layout without a display (Qt's offscreen platform), with the same
// plotting code as the workbench's Study tab. Built only with VSA_BUILD_GUI.
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <stdexcept>
#include <string_view>

#include "commands.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/widgets/plots/study_figure.hpp"

namespace vsa::cli {

namespace {

struct PlotOptions {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  int width = 1000;
  int height = 0;
};

void plot_command(const PlotOptions& o) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "vsa-sim";
  char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  const Study study = load_study(o.file, o.sets);
  // Rendered to a scratch file first, then copied through an OutputFile: every write checked,
  // and the figure appears complete or not at all (a failed render leaves the old one).
  QTemporaryDir scratch;
  if (!scratch.isValid()) {
    throw IoError("cannot create a scratch directory: " + scratch.errorString().toStdString());
  }
  const QString out = QString::fromStdString(o.out);
  const QString figure = scratch.filePath(QStringLiteral("figure.") + QFileInfo(out).suffix());
  QString error;
  if (!widgets::render_study(study, figure, o.width, o.height, &error)) {
    throw std::runtime_error(error.replace(figure, out).toStdString());
  }
  QFile rendered(figure);
  if (!rendered.open(QIODevice::ReadOnly)) {
    throw IoError("cannot write " + o.out + ": " + rendered.errorString().toStdString());
  }
  const QByteArray bytes = rendered.readAll();
  OutputFile file(o.out == "/dev/stdout" ? std::string("-") : o.out);
  file.write(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  file.commit();
}

}  // namespace

void register_plot(CLI::App& app) {
  auto opts = std::make_shared<PlotOptions>();
  auto* cmd = app.add_subcommand("plot", "render a study as a figure (PNG, SVG or PDF), headless");
  cmd->add_option("file", opts->file, "study or scenario JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "figure file: .png, .svg or .pdf")->required();
  cmd->add_option("--set", opts->sets, "override a key, e.g. --set sim.duration=1");
  cmd->add_option("--width", opts->width, "width in pixels")->check(CLI::PositiveNumber);
  cmd->add_option("--height", opts->height, "height in pixels (default: 260 per panel)");
  cmd->callback([opts] { plot_command(*opts); });
}

}  // namespace vsa::cli
