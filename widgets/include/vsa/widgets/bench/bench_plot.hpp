#pragma once
// The bench panel's plots: the live view (drained from the loop's SPSC sample ring each poll, the
// last kWindowS…2·kWindowS s kept, t in rig time since the first sample so a stalled rig draws no
// plateau) and the replay view (a log's armed rows with the simulation over them).
#include <QCoreApplication>
#include <cstdint>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/on_rig_session.hpp"

namespace vsa::widgets {

class PlotView;
struct BenchReplay;

class BenchPlot {
  Q_DECLARE_TR_FUNCTIONS(BenchPlot)

 public:
  static constexpr double kWindowS = 10.0;  // s of samples the live view keeps

  BenchPlot();  // the PlotView has no parent until the caller lays it out

  PlotView* view() const { return view_; }
  // A new link: no samples, no replayed simulation, the time axis at 0…kWindowS.
  void clear();
  // Takes what the loop has sampled since the last call (bounded per call) and redraws.
  void drain(hw::BenchLoop& loop);
  void drain(hw::OnRigSession& session);  // the same from the on-rig session's ring
  void showReplay(const BenchReplay& replay);

  // The samples shown (T_cmd in Sample::T_pm, T_meas in Sample::T_a).
  const std::vector<Sample>& plotted() const { return window_; }
  const hw::BenchSample& lastSample() const { return last_sample_; }
  std::uint64_t samplesReceived() const { return samples_received_; }

 private:
  template <class Source>
  void drainFrom(Source& source);
  void hideEmptySimTraces();

  PlotView* view_ = nullptr;
  int series_ = -1;
  std::vector<Sample> window_;
  double rig_t0_ = 0.0;  // s, rig clock at the first sample: the plots' t = 0
  hw::BenchSample last_sample_{};
  std::uint64_t samples_received_ = 0;
};

}  // namespace vsa::widgets
