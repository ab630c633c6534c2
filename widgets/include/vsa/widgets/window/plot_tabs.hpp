#pragma once
// The window's central tabs: the live plots of the running simulation (time and X–Y), the study
// with every variant and the ghost of its previous result, the bench, and the frequency response
// of the current scenario's linear model (issue 14), and a sweep of two keys (issue 13). Draws what
// the model holds; the live plots take the new samples from the model on a timer.
#include <QString>
#include <QTabWidget>
#include <QTimer>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "vsa/workbench/run_result.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::widgets {

class BenchPanel;
class FrequencyTab;
class PlotView;
class SweepTab;
class TriggerBar;

class PlotTabs : public QTabWidget {
  Q_OBJECT

 public:
  static constexpr int kDrainIntervalMs = 15;  // ≈ 60 redraws per second when drawing is cheap
  PlotTabs(workbench::Workbench& model, QWidget* parent = nullptr);

  BenchPanel* bench() const { return bench_; }
  FrequencyTab* frequency() const { return frequency_; }
  SweepTab* sweep() const { return sweep_; }
  PlotView* live() const { return live_; }
  TriggerBar* liveTrigger() const { return live_trigger_; }
  PlotView* study() const { return study_; }
  // The shown tab's plot when Measure can read it (Live or Study), else nullptr.
  PlotView* measurableView() const;
  // The shown tab's plot when its layout is free (Live or Study), else none.
  std::optional<workbench::PlotArea> shownArea() const;
  // The model's layout of `area` changed: its plot is laid out again with the same runs, and a
  // zoom the user made stays.
  void layoutChanged(workbench::PlotArea area);
  // The imported logs changed: both plots draw them.
  void logsChanged();
  // The scenario was loaded or edited: the Frequency tab recomputes its curves.
  void scenarioChanged();
  // The study's layout and title, without runs yet.
  void showStudy();
  void showStudyTab();  // brings the Study tab forward (where the imported logs are drawn)
  // The study's runs over the ghost of the previous ones; a zoom the user made stays.
  void showResults(const std::vector<workbench::RunResult>& runs);
  // The live plots start again at t = 0 (with the pinned reference, if any); their panels are
  // laid out again when the loop closed or opened (or on the first run).
  void restartLive(bool layout_changed);
  void showReference();
  void autoscale();
  // .png/.svg/.pdf: the plots of the shown tab; .csv: its data (zoomed range). False (with a
  // message) when it can't.
  bool exportTo(const QString& path);
  // Redraws of the live plots since the start, for the benchmarks.
  long long framesDrawn() const { return frames_; }

 signals:
  void message(const QString& text, bool error);
  void readout(const QString& text);
  void timeShown(double t_s);
  void drained();  // every tick of the drain timer, with or without new samples

 private:
  void drain();
  // A trigger's capture on the Live plot (sweep display), or the run rolling in it again.
  void showLiveCapture();
  void showLiveRoll();
  void appendXy(std::span<const Sample> batch);  // every xy_stride_-th live sample
  // The live plot's series from the model: the run (series 0), the logs, the reference.
  void fillLive();
  void relayoutLive();

  workbench::Workbench& model_;
  QWidget* live_page_ = nullptr;  // the Live tab: the trigger row above the live plot
  TriggerBar* live_trigger_ = nullptr;
  PlotView* live_ = nullptr;
  double live_t_s_ = 0.0;  // s, the newest live sample's time
  PlotView* study_ = nullptr;
  PlotView* xy_ = nullptr;
  std::size_t xy_stride_ = 1, xy_seen_ = 0;  // the X–Y curves keep every xy_stride_-th sample
  std::vector<Sample> xy_points_;            // the last drain's kept samples (capacity kept)
  BenchPanel* bench_ = nullptr;  // bench mode against the rig or the virtual rig (hardware/)
  FrequencyTab* frequency_ = nullptr;
  SweepTab* sweep_ = nullptr;
  QTimer drain_timer_;
  long long frames_ = 0;
  bool live_running_ = false;  // as of the last drain: Run turns autoscale back on
};

}  // namespace vsa::widgets
