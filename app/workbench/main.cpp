// vsa-workbench: the Qt 6 desktop workbench. Starts on the built-in simulated plant with the
// paper's Figure 7 study loaded (or the study / session given on the command line).
#include <QApplication>
#include <QCommandLineParser>
#include <QTabWidget>
#include <algorithm>

#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/window/main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("VSA Workbench"));
  QApplication::setApplicationName(QStringLiteral("vsa-workbench"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  QCommandLineParser cli;
  cli.setApplicationDescription(
      QStringLiteral("Workbench for the two-inertia variable stiffness actuator"));
  cli.addHelpOption();
  cli.addVersionOption();
  const QCommandLineOption study({QStringLiteral("s"), QStringLiteral("study")},
                                 QStringLiteral("Open this study or scenario file."),
                                 QStringLiteral("FILE"));
  const QCommandLineOption session(
      QStringLiteral("session"), QStringLiteral("Open this session file."), QStringLiteral("FILE"));
  const QCommandLineOption run(QStringLiteral("run"), QStringLiteral("Start the run at once."));
  const QCommandLineOption tab(QStringLiteral("tab"),
                               QStringLiteral("Show this tab: live, study, xy or bench."),
                               QStringLiteral("TAB"), QStringLiteral("live"));
  const QCommandLineOption bench_arm(
      QStringLiteral("bench-arm"),
      QStringLiteral("Bench tab: connect to the virtual rig and arm at once (for demos)."));
  cli.addOptions({study, session, run, tab, bench_arm});
  cli.process(app);

  vsa::widgets::MainWindow window;
  vsa::workbench::Workbench& model = window.model();
  if (cli.isSet(session)) {
    model.open_session(cli.value(session).toStdString());
  } else if (cli.isSet(study)) {
    model.open_study(cli.value(study).toStdString());
  } else {
    model.open_default();
  }
  const QStringList tabs = {QStringLiteral("live"), QStringLiteral("study"), QStringLiteral("xy"),
                            QStringLiteral("bench")};
  window.tabs()->setCurrentIndex(std::max(0, static_cast<int>(tabs.indexOf(cli.value(tab)))));
  window.show();
  if (cli.isSet(run)) model.run();
  if (cli.isSet(bench_arm)) window.benchPanel()->connectAndArm();
  return QApplication::exec();
}
