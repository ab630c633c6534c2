// The bench loop's sequence bookkeeping against a scripted rig: gaps are counted as dropped,
// old or repeated frames as out of order and never acted on.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/crc.hpp"

using namespace std::chrono_literals;
namespace proto = vsa::proto;

namespace {

class CountingController : public vsa::Controller {
 public:
  explicit CountingController(std::atomic<int>& n) : n_(n) {}
  vsa::Command update(const vsa::Measurement&, const vsa::ReferenceSample&, double) override {
    ++n_;
    return {};
  }
  void reset() override {}
  void set_gains(const vsa::ControllerGains&) override {}
  void set_model(const vsa::ControllerModel&) override {}

 private:
  std::atomic<int>& n_;
};

void send(int fd, const proto::Message& m) {
  std::uint8_t buf[proto::kMaxWireFrame];
  const std::size_t n = proto::encode_frame<vsa::hw::BoostCrc16>(m, buf, sizeof buf);
  ASSERT_EQ(::write(fd, buf, n), static_cast<ssize_t>(n));
}

}  // namespace

TEST(BenchSequence, GapsAreDroppedAndOldFramesIgnored) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  std::atomic<int> updates{0};
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a counting law, not a scenario
  cfg.watchdog_periods = 5000;
  vsa::hw::BenchLoop bench(vsa::hw::make_fd_transport(sv[1], "host"),
                           std::make_unique<CountingController>(updates), cfg);
  bench.start();
  proto::RigInfo info;
  info.watchdog_ms = 100;
  send(sv[0], proto::make_message(info));
  ASSERT_EQ(bench.wait_for({vsa::hw::BenchState::kDisarmed}, 5), vsa::hw::BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  // Twelve clean frames first: an arm request takes effect after ten believed ones.
  std::vector<std::uint16_t> seqs;
  for (std::uint16_t q = 0; q < 12; ++q) seqs.push_back(q);
  // Then 12 13 14 | 17 (gap of 2) | 16, 17 old | 18 | 11 old (65535 behind) | 19.
  for (std::uint16_t q : {12, 13, 14, 17, 16, 17, 18, 11, 19}) seqs.push_back(q);
  for (std::uint16_t q : seqs) {
    proto::Telemetry t;
    t.seq = q;
    t.rig_time_us = 1000u * q;
    send(sv[0], proto::make_message(t));
    std::this_thread::sleep_for(2ms);
  }
  const std::vector<std::uint16_t> expected = {0, 1,  2,  3,  4,  5,  6,  7,  8,
                                               9, 10, 11, 12, 13, 14, 17, 18, 19};
  const auto end = std::chrono::steady_clock::now() + 5s;
  vsa::hw::BenchSample s;
  std::vector<std::uint16_t> used;
  int armed_cycles = 0;
  while (used.size() < expected.size() && std::chrono::steady_clock::now() < end) {
    while (bench.pop_sample(s)) {
      used.push_back(s.seq);
      armed_cycles += s.armed ? 1 : 0;
    }
    std::this_thread::sleep_for(1ms);
  }
  bench.stop();
  const auto st = bench.status();
  EXPECT_EQ(used, expected);
  EXPECT_EQ(st.link.telemetry, expected.size());
  EXPECT_EQ(st.link.dropped, 2u);
  EXPECT_EQ(st.link.out_of_order, 3u);
  // Armed from the tenth believed frame on; every armed cycle, and nothing else, reached the law.
  EXPECT_GE(armed_cycles, 6) << "the gapped frames ran armed";
  EXPECT_EQ(updates.load(), armed_cycles) << "old frames never reach the controller";
  ::close(sv[0]);
}
