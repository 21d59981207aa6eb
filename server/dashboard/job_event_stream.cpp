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
                               std::int64_t from_seq, SseMessageCache* cache)
    : store_(store),
      hub_(hub),
      cache_(cache),
      job_id_(std::move(job_id)),
      next_seq_(std::max<std::int64_t>(1, from_seq)),
      last_sent_(std::chrono::steady_clock::now()) {
  hub_token_ = hub_.subscribe(job_id_, listener());
}

JobEventStream::~JobEventStream() {
  on_news(nullptr);
  hub_.unsubscribe(job_id_, hub_token_);
}

StreamHub::Listener JobEventStream::listener() {
  return [relay = relay_](std::int64_t, bool) {
    std::lock_guard lock(relay->mutex);
    if (relay->news) relay->news();
  };
}

void JobEventStream::on_news(std::function<void()> news) {
  std::lock_guard lock(relay_->mutex);
  relay_->news = std::move(news);
}

std::optional<std::string> JobEventStream::read_events() {
  // The hub's recent events while it still holds next_seq_, else the store.
  std::vector<JobEvent> events;
  if (auto recent = hub_.recent(job_id_, next_seq_, kBatch)) {
    events = std::move(*recent);
  } else {
    auto stored = store_.events(job_id_, next_seq_, kBatch);
    if (!stored) return std::nullopt;  // the job is gone
    events = std::move(*stored);
  }
  batch_full_ = events.size() >= static_cast<std::size_t>(kBatch);
  std::string chunk;
  for (const JobEvent& e : events) {
    next_seq_ = e.seq + 1;
    const auto message = message_of(e);
    if (!message) continue;
    chunk += message->text;
    if (message->terminal) {
      chunk += "event: end\ndata: {}\n\n";
      ended_ = true;
      break;
    }
  }
  return chunk;
}

std::shared_ptr<const SseMessageCache::Message> JobEventStream::message_of(const JobEvent& e) {
  if (cache_)
    if (auto cached = cache_->find(job_id_, e.seq)) return cached;
  const auto event = to_proto(e);
  const auto json = event ? job_event_json(*event) : std::nullopt;
  if (!json) return nullptr;
  auto made = std::make_shared<const SseMessageCache::Message>(
      SseMessageCache::Message{sse_message(e.seq, e.kind, *json), is_terminal_event(*event)});
  if (cache_) cache_->put(job_id_, e.seq, made);
  return made;
}

StreamSource::Poll JobEventStream::poll() {
  const auto now = std::chrono::steady_clock::now();
  const Poll over{std::nullopt, now};
  if (ended_) return over;
  auto chunk = read_events();
  if (!chunk) return over;
  if (!chunk->empty()) {
    last_sent_ = now;
    return {std::move(chunk), ended_ || batch_full_ ? now : now + kHeartbeat};
  }

  // Nothing new. The store marks a job terminal just before it stores (then publishes) the
  // terminal state change, and the hub closes the job's stream after that: until then, or
  // for kTerminalEventGrace for a job that ended before this server started, more may come.
  const auto job = store_.find(job_id_);
  if (!job) return over;  // deleted
  if (is_terminal(job->state)) {
    if (!terminal_seen_) terminal_seen_ = now;
    if (hub_.closed(job_id_) || now - *terminal_seen_ >= kTerminalEventGrace) {
      chunk = read_events();  // what was stored before the close
      if (!chunk) return over;
      if (!ended_) *chunk += "event: end\ndata: {}\n\n";
      ended_ = true;
      return {std::move(chunk), now};
    }
    return {std::string(), *terminal_seen_ + kTerminalEventGrace};
  }
  if (now - last_sent_ >= kHeartbeat) {
    last_sent_ = now;
    return {std::string(": heartbeat\n\n"), now + kHeartbeat};
  }
  return {std::string(), last_sent_ + kHeartbeat};
}

}  // namespace hotbed::server
