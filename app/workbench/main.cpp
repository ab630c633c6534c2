// vsa-workbench: the Qt 6 desktop workbench. Starts on the built-in simulated plant with the
// paper's Figure 7 study loaded (or the study / session given on the command line).
#include <QApplication>
#include <QCommandLineParser>
#include <QEvent>
#include <QLabel>
#include <QMessageBox>
#include <QTabWidget>
#include <QTextStream>
#include <QTimer>
#include <cstdio>
#include <vector>

#include "vsa/core/resources.hpp"
#include "vsa/core/version.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/plots/trigger_bar.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace {

// In the order of PlotTabs (new tabs come last, so saved sessions keep their indices).
const QStringList kTabs = {QStringLiteral("live"),      QStringLiteral("study"),
                           QStringLiteral("xy"),        QStringLiteral("bench"),
                           QStringLiteral("frequency"), QStringLiteral("sweep")};

// QGuiApplication takes some options for itself and removes them from argv, with one dash or
// two: "--session FILE" went to Qt's session manager and never reached the parser ("--session=F"
// did, as Qt does not know that spelling). So the workbench's own options are taken out before
// Qt sees the arguments; whatever Qt leaves is parsed after them (unknown options are refused).
struct SplitArguments {
  QStringList ours;           // the program name, then our options with their values
  std::vector<char*> for_qt;  // the program name and the rest, for QApplication
};

SplitArguments split_arguments(int argc, char** argv, const QStringList& with_value,
                               const QStringList& flags, const QStringList& short_with_value) {
  SplitArguments split;
  split.ours << QString::fromLocal8Bit(argv[0]);
  split.for_qt.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const QString arg = QString::fromLocal8Bit(argv[i]);
    if (arg == QStringLiteral("--")) {  // the rest are file names: ours
      for (; i < argc; ++i) split.ours << QString::fromLocal8Bit(argv[i]);
      break;
    }
    const QString name =
        arg.startsWith(QStringLiteral("--")) ? arg.mid(2).section(u'=', 0, 0) : QString();
    const bool long_value = with_value.contains(name);
    const bool short_value =
        arg.size() >= 2 && arg[0] == u'-' && arg[1] != u'-' && short_with_value.contains(arg[1]);
    if (long_value || short_value) {
      split.ours << arg;
      // "--study FILE" and "-s FILE" take the next word; "--study=FILE" and "-sFILE" do not.
      const bool value_follows = long_value ? !arg.contains(u'=') : arg.size() == 2;
      if (value_follows && i + 1 < argc) split.ours << QString::fromLocal8Bit(argv[++i]);
    } else if (flags.contains(name)) {
      split.ours << arg;
    } else {
      split.for_qt.push_back(argv[i]);
    }
  }
  split.for_qt.push_back(nullptr);  // argv[argc] is null
  return split;
}

// --print-loaded: what the window opened, one "key: value" a line (for scripts and the tests).
void print_loaded(const vsa::widgets::MainWindow& window) {
  const vsa::workbench::Workbench& model = window.model();
  const auto& doc = model.document();
  const auto* status = window.findChild<QLabel*>(QStringLiteral("status.message"));
  QTextStream out(stdout);
  out << "study: "
      << (doc.path().empty() ? QStringLiteral("(built-in default)")
                             : QString::fromStdString(doc.path()))
      << '\n'
      << "variants: " << doc.study().variants.size() << '\n'
      << "variant: "
      << QString::fromStdString(doc.study().variants[static_cast<std::size_t>(doc.variant())].label)
      << '\n'
      << "session: "
      << (model.session_path().empty() ? QStringLiteral("(none)")
                                       : QString::fromStdString(model.session_path()))
      << '\n'
      << "tab: " << kTabs.value(window.tabs()->currentIndex()) << '\n'
      << "running: " << (model.worker().running() ? "yes" : "no") << '\n'
      << "bench: " << (window.benchPanel()->connected() ? "connected" : "not connected") << '\n'
      << "logs: " << model.logs().size() << '\n'
      << "title: " << window.windowTitle() << '\n'
      << "status: " << (status != nullptr ? status->text() : QString()) << '\n';
}

// --quit-after-first-frame: quits once the first widget has painted, when the start-up path
// (resources, the default study, every panel) has run and drawn; for the package test and smoke
// tests of an installed copy.
class QuitAfterFirstFrame : public QObject {
 public:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint && !quitting_) {
      quitting_ = true;
      QTimer::singleShot(0, qApp, &QCoreApplication::quit);  // after the rest of this frame
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  bool quitting_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  const QCommandLineOption study({QStringLiteral("s"), QStringLiteral("study")},
                                 QStringLiteral("Open this study or scenario file."),
                                 QStringLiteral("FILE"));
  const QCommandLineOption session(
      QStringLiteral("session"), QStringLiteral("Open this session file."), QStringLiteral("FILE"));
  const QCommandLineOption run(QStringLiteral("run"), QStringLiteral("Start the run at once."));
  const QCommandLineOption tab(
      QStringLiteral("tab"),
      QStringLiteral("Show this tab: live, study, xy, bench, frequency or sweep."),
      QStringLiteral("TAB"), QStringLiteral("live"));
  const QCommandLineOption bench_arm(
      QStringLiteral("bench-arm"),
      QStringLiteral("Bench tab: connect to the virtual rig and arm at once (for demos)."));
  const QCommandLineOption trigger(
      QStringLiteral("trigger"),
      QStringLiteral("Live tab: trigger on COLUMN rising through LEVEL, e.g. e1:0.01 (for demos)."),
      QStringLiteral("COLUMN:LEVEL"));
  const QCommandLineOption log(
      QStringLiteral("log"),
      QStringLiteral("Lay this bench log or run CSV beside the study's runs (its arm at t = 0)."),
      QStringLiteral("FILE"));
  const QCommandLineOption print(
      QStringLiteral("print-loaded"),
      QStringLiteral("Open what the other options say, print what was opened and exit."));
  const QCommandLineOption first_frame(
      QStringLiteral("quit-after-first-frame"),
      QStringLiteral("Show the window and quit once it has been drawn (smoke test)."));
  // Our own --version: the same text as vsa-sim's and vsa-rig-sim's (with the paper).
  const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                   QStringLiteral("Displays version information."));

  SplitArguments args =
      split_arguments(argc, argv,
                      {QStringLiteral("study"), QStringLiteral("session"), QStringLiteral("tab"),
                       QStringLiteral("trigger"), QStringLiteral("log")},
                      {QStringLiteral("run"), QStringLiteral("bench-arm"),
                       QStringLiteral("print-loaded"), QStringLiteral("quit-after-first-frame")},
                      {QStringLiteral("s")});
  int qt_argc = static_cast<int>(args.for_qt.size()) - 1;
  QApplication app(qt_argc, args.for_qt.data());
  QApplication::setOrganizationName(QStringLiteral("VSA Workbench"));
  QApplication::setApplicationName(QStringLiteral("vsa-workbench"));
  QApplication::setApplicationVersion(QString::fromUtf8(vsa::version()));

  QCommandLineParser cli;
  cli.setApplicationDescription(
      QStringLiteral("Workbench for the two-inertia variable stiffness actuator"));
  cli.addHelpOption();
  cli.addOptions({version, study, session, run, tab, bench_arm, trigger, log, print, first_frame});
  cli.process(args.ours + QApplication::arguments().mid(1));
  if (cli.isSet(version)) {
    std::printf("%s\n", vsa::version_text("vsa-workbench").c_str());
    return 0;
  }

  const qsizetype tab_index = kTabs.indexOf(cli.value(tab).toLower());
  if (tab_index < 0) {
    std::fprintf(stderr,
                 "vsa-workbench: unknown tab \"%s\" (live, study, xy, bench, frequency or sweep)\n",
                 qPrintable(cli.value(tab)));
    return 2;
  }

  // Without its studies and lessons the workbench cannot start; say where it looked.
  try {
    vsa::resource_dir();
  } catch (const vsa::ResourceError& e) {
    std::fprintf(stderr, "vsa-workbench: %s\n", e.what());
    if (QGuiApplication::platformName() != QStringLiteral("offscreen")) {
      QMessageBox::critical(nullptr, QStringLiteral("VSA Workbench"), QString::fromUtf8(e.what()));
    }
    return 1;
  }

  vsa::widgets::MainWindow window;
  // A file that cannot be opened is reported (status bar and stderr) and the default opens.
  if (!window.openAtStart(cli.value(study), cli.value(session))) {
    const auto* status = window.findChild<QLabel*>(QStringLiteral("status.message"));
    std::fprintf(stderr, "vsa-workbench: %s\n", qPrintable(status->text()));
  }
  // A log that cannot be read is reported as one opened from the Logs dock, and the run goes on.
  if (cli.isSet(log) && !window.model().import_log(cli.value(log).toStdString())) {
    const auto* status = window.findChild<QLabel*>(QStringLiteral("status.message"));
    std::fprintf(stderr, "vsa-workbench: %s\n", qPrintable(status->text()));
  }
  // A session shows the tab it was saved with, unless --tab says otherwise.
  if (cli.isSet(tab)) window.tabs()->setCurrentIndex(static_cast<int>(tab_index));
  if (cli.isSet(trigger)) {
    const QStringList parts = cli.value(trigger).split(QLatin1Char(':'));
    bool number = false;
    const double level = parts.size() == 2 ? parts[1].toDouble(&number) : 0.0;
    if (!number || !qobject_cast<vsa::widgets::PlotTabs*>(window.tabs())
                        ->liveTrigger()
                        ->start(parts[0], level)) {
      std::fprintf(stderr,
                   "vsa-workbench: --trigger wants COLUMN:LEVEL, e.g. e1:0.01, not \"%s\"\n",
                   qPrintable(cli.value(trigger)));
      return 2;
    }
  }
  if (cli.isSet(run)) window.model().run();
  if (cli.isSet(bench_arm)) window.benchPanel()->connectAndArm();
  if (cli.isSet(print)) {
    print_loaded(window);
    return 0;
  }
  QuitAfterFirstFrame quit_after_first_frame;
  if (cli.isSet(first_frame)) app.installEventFilter(&quit_after_first_frame);
  window.show();
  return QApplication::exec();
}
