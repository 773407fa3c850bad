// A MessageSource fed by its backend through a queue (what the sim and replay backends use).
#pragma once

#include <deque>

#include "robot/drivers/message_source.h"

namespace sws::robot {

template <class Message>
class QueuedSource final : public MessageSource<Message> {
 public:
  explicit QueuedSource(std::string channel) : channel_(std::move(channel)) {}
  const std::string& channel() const override { return channel_; }
  std::optional<Message> Next() override {
    if (queue_.empty()) return std::nullopt;
    Message m = std::move(queue_.front());
    queue_.pop_front();
    return m;
  }
  void Push(const Message& m) { queue_.push_back(m); }
  size_t pending() const { return queue_.size(); }

 private:
  std::string channel_;
  std::deque<Message> queue_;
};

}  // namespace sws::robot
