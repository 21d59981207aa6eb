#include "server/dashboard/job_event_stream.h"

#include <google/protobuf/util/json_util.h>

#include "server/service/job_convert.h"

namespace hotbed::server {

std::string sse_message(std::int64_t id, std::string_view event, std::string_view data) {
  std::string m = "id: " + std::to_string(id) + "\nevent: ";
  m += event;
  m += "\ndata: ";
  m += data;
  return m + "\n\n";
}

std::optional<std::string> job_event_json(const v1::JobEvent& event) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;  // a time of 0 is still a time
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(event, &json, options).ok()) return std::nullopt;
  return json;
}

JobEventStream::JobEventStream(JobStore& store, StreamHub& hub, std::string job_id,
                               std::int64_t from_seq)
    : store_(store),
      hub_(hub),
      job_id_(std::move(job_id)),
      next_seq_(std::max<std::int64_t>(1, from_seq)) {
  hub_token_ = hub_.subscribe(job_id_, listener());
}

JobEventStream::~JobEventStream() { hub_.unsubscribe(job_id_, hub_token_); }

StreamHub::Listener JobEventStream::listener() {
  return [this](std::int64_t, bool) {
    {
      std::lock_guard lock(mutex_);
      ++wakeups_;
    }
    changed_.notify_all();
  };
}

void JobEventStream::cancel() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  changed_.notify_all();
}

std::optional<std::string> JobEventStream::next() {
  if (ended_) return std::nullopt;
  std::uint64_t seen = 0;
  {
    std::lock_guard lock(mutex_);
    if (cancelled_) return std::nullopt;
    seen = wakeups_;
  }
  // Read what is there: the hub's recent events while it still holds next_seq_, else the store.
  std::vector<JobEvent> events;
  if (auto recent = hub_.recent(job_id_, next_seq_, kBatch)) {
    events = std::move(*recent);
  } else {
    auto stored = store_.events(job_id_, next_seq_, kBatch);
    if (!stored) return std::nullopt;  // the job is gone
    events = std::move(*stored);
  }
  if (!events.empty()) {
    std::string chunk;
    for (const JobEvent& e : events) {
      next_seq_ = e.seq + 1;
      const auto event = to_proto(e);
      const auto json = event ? job_event_json(*event) : std::nullopt;
      if (!json) continue;
      chunk += sse_message(e.seq, e.kind, *json);
      if (is_terminal_event(*event)) {
        chunk += "event: end\ndata: {}\n\n";
        ended_ = true;
        break;
      }
    }
    return chunk;
  }
  // Nothing new. A job that ended before this stream (its terminal event already read by an
  // earlier connection) has nothing more to say.
  if (auto job = store_.find(job_id_); !job || is_terminal(job->state)) {
    // The terminal event is stored just after the transition: look once more.
    if (auto late = store_.events(job_id_, next_seq_, 1); job && late && !late->empty())
      return next();
    ended_ = true;
    return std::string("event: end\ndata: {}\n\n");
  }
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, kHeartbeat, [&] { return cancelled_ || wakeups_ != seen; });
  if (cancelled_) return std::nullopt;
  return std::string(": heartbeat\n\n");
}

}  // namespace hotbed::server
