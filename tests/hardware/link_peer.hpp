#pragma once
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "vsa/hardware/protocol.hpp"
#include "vsa/hardware/transport.hpp"

// A peer on a serial port or pty for the hardware tests: every message received, in order, a
// way to wait for one, and a way to send (the host's end of a link to the virtual rig, or a reader
// left on the pty of a host that died).
class LinkPeer {
 public:
  explicit LinkPeer(const std::string& port) : tr_(vsa::hw::make_serial_transport(port, 0)) {
    tr_->open(io_);
    tr_->async_read(
        [this](const vsa::proto::Message& m) {
          std::lock_guard<std::mutex> lock(mu_);
          got_.push_back(m);
          cv_.notify_all();
        },
        [](const std::string&) {});
    thread_ = std::thread([this] { io_.run(); });
  }
  ~LinkPeer() {
    boost::asio::post(io_, [this] { tr_->close(); });
    io_.stop();
    thread_.join();
  }
  void send(const vsa::proto::Message& m) {
    boost::asio::post(io_, [this, m] { tr_->write(m); });
  }
  // Waits (at most `cap` of wall time, a failure bound only) until pred(messages) holds.
  template <class P>
  bool wait(P pred, std::chrono::milliseconds cap = std::chrono::milliseconds(5000)) {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, cap, [&] { return pred(got_); });
  }
  std::vector<vsa::proto::Message> messages() {
    std::lock_guard<std::mutex> lock(mu_);
    return got_;
  }

 private:
  boost::asio::io_context io_;
  std::unique_ptr<vsa::hw::Transport> tr_;
  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<vsa::proto::Message> got_;
};
