#pragma once
// A transport that passes every call on to the one it wraps: the tests' wrappers of a link (a rig
// that lies, a host that stalls, mutes, fails or records) override only what they change.
#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>
#include <utility>

#include "vsa/hardware/transport.hpp"

namespace vsa::test {

class ForwardingLink : public vsa::hw::Transport {
 public:
  explicit ForwardingLink(std::unique_ptr<vsa::hw::Transport> inner) : inner_(std::move(inner)) {}
  void open(boost::asio::io_context& io) override { inner_->open(io); }
  void close() override { inner_->close(); }
  bool is_open() const override { return inner_->is_open(); }
  void write(const vsa::proto::Message& m) override { inner_->write(m); }
  void async_read(MessageHandler on_message, ErrorHandler on_error) override {
    inner_->async_read(std::move(on_message), std::move(on_error));
  }
  vsa::hw::LinkCounters counters() const override { return inner_->counters(); }
  std::string describe() const override { return inner_->describe(); }
  void set_impairments(const vsa::hw::Impairments& imp) override { inner_->set_impairments(imp); }

 protected:
  vsa::hw::Transport& inner() const { return *inner_; }

 private:
  std::unique_ptr<vsa::hw::Transport> inner_;
};

}  // namespace vsa::test
