#include "server/service/simulation_service.h"

#include <google/protobuf/util/time_util.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <system_error>
#include <tuple>

#include "hotbed/case/case_json.h"
#include "hotbed/case/start_state_check.h"
#include "hotbed/core/sha256.h"
#include "server/events/newest_frame.h"
#include "server/service/fetch_reactor.h"
#include "server/service/job_convert.h"
#include "server/service/rich_status.h"
#include "server/service/watch_reactor.h"

namespace hotbed::server {
namespace {

constexpr std::size_t kMaxTextBytes = 256;

template <typename Reactor>
Reactor* finish_unary(Reactor* reactor, const grpc::Status& status) {
  reactor->Finish(status);
  return reactor;
}

std::optional<std::string_view> metadata(grpc::CallbackServerContext* context,
                                         std::string_view key) {
  const auto& md = context->client_metadata();
  const auto it = md.find(grpc::string_ref(key.data(), key.size()));
  if (it == md.end()) return std::nullopt;
  return std::string_view(it->second.data(), it->second.size());
}

void check_text(std::vector<FieldError>& errors, const std::string& field, const std::string& value,
                std::size_t min_bytes) {
  if (value.size() > kMaxTextBytes) {
    errors.push_back({field, "must be at most 256 bytes, got " + std::to_string(value.size())});
  } else if (value.size() < min_bytes) {
    errors.push_back({field, "must not be empty"});
  }
}

// The job id an ALREADY_EXISTS message names ("… used for job j-0123456789abcdef …").
std::string job_id_in(const std::string& message) {
  const std::size_t at = message.find("job j-");
  if (at == std::string::npos) return "";
  const std::string id = message.substr(at + 4, 18);
  return is_job_id(id) ? id : "";
}

// ListJobs page tokens: the sort key of the page's last job and a hash of the filters,
// "c<created_ms hex>.<job id>.<filter hash>".
struct ListCursor {
  std::int64_t created_ms = 0;
  std::string id;
};

std::string filter_hash(const v1::ListJobsRequest& r) {
  std::vector<int> states(r.states().begin(), r.states().end());
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  std::string text = "s";
  for (const int s : states) text += std::to_string(s) + ",";
  std::map<std::string, std::string> labels(r.label_selector().begin(), r.label_selector().end());
  for (const auto& [k, v] : labels) {
    text += "|" + std::to_string(k.size()) + ":" + k + "=" + std::to_string(v.size()) + ":" + v;
  }
  return sha256_hex(text).substr(0, 16);
}

std::string encode_cursor(const ListCursor& c, const std::string& hash) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(c.created_ms));
  return std::string("c") + buf + "." + c.id + "." + hash;
}

std::optional<ListCursor> decode_cursor(const std::string& token, const std::string& hash) {
  if (token.size() < 2 || token[0] != 'c') return std::nullopt;
  const std::size_t dot1 = token.find('.');
  if (dot1 == std::string::npos) return std::nullopt;
  const std::size_t dot2 = token.find('.', dot1 + 1);
  if (dot2 == std::string::npos) return std::nullopt;
  ListCursor c;
  const std::string ms = token.substr(1, dot1 - 1);
  if (ms.empty() || ms.size() > 16 ||
      ms.find_first_not_of("0123456789abcdef") != std::string::npos) {
    return std::nullopt;
  }
  c.created_ms = static_cast<std::int64_t>(std::stoull(ms, nullptr, 16));
  c.id = token.substr(dot1 + 1, dot2 - dot1 - 1);
  if (!is_job_id(c.id) || token.substr(dot2 + 1) != hash) return std::nullopt;
  return c;
}

// Newest first: create_time descending, then id.
bool newer(const JobRecord& a, const JobRecord& b) {
  return std::tie(b.created_ms, a.id) < std::tie(a.created_ms, b.id);
}

std::string state_list(const std::vector<JobState>& states) {
  std::string s;
  for (const JobState st : states) s += (s.empty() ? "" : " or ") + std::string(job_state_name(st));
  return s;
}

}  // namespace

SimulationService::SimulationService(JobStore& store, StreamHub& hub, CancelRegistry* cancels,
                                     Authenticator auth, ServiceOptions options)
    : auth_(std::move(auth)),
      ctx_(store, hub, cancels, std::move(options)),
      start_time_(std::chrono::system_clock::now()) {
  if (ctx_.options.case_base_dir.empty()) ctx_.options.case_base_dir = store.data_dir() / "cases";
}

SimulationService::~SimulationService() {
  ctx_.io.stop();
  ctx_.runner.stop();
}

grpc::ServerUnaryReactor* SimulationService::finish_on_io(grpc::CallbackServerContext* context,
                                                          const grpc::Status& who,
                                                          std::function<grpc::Status()> work) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  if (!who.ok()) return finish_unary(reactor, who);
  // The reactor and the request and response it answers live until Finish().
  ctx_.io.post([reactor, work = std::move(work)] { finish_unary(reactor, work()); });
  return reactor;
}

void SimulationService::begin_shutdown() {
  ctx_.shutting_down.store(true);
  ctx_.end_watches();
}

grpc::Status SimulationService::identify(grpc::CallbackServerContext* context,
                                         std::string& identity) const {
  if (ctx_.shutting_down.load()) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down; retry");
  }
  const auto who = auth_.identify(metadata(context, "authorization"));
  if (!who) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "this server needs an `authorization: Bearer <token>` entry with a known "
                        "token");
  }
  identity = *who;
  return grpc::Status::OK;
}

grpc::Status SimulationService::identify_writer(grpc::CallbackServerContext* context,
                                                std::string& identity,
                                                std::string_view action) const {
  if (grpc::Status status = identify(context, identity); !status.ok()) return status;
  if (auth_.may_write(metadata(context, "authorization"))) return grpc::Status::OK;
  return grpc::Status(
      grpc::StatusCode::PERMISSION_DENIED,
      "the token of " + identity + " is read-only: it may not " + std::string(action) + " jobs");
}

// ---------------------------------------------------------------------------------------------
// Unary calls

grpc::ServerUnaryReactor* SimulationService::SubmitJob(grpc::CallbackServerContext* context,
                                                       const v1::SubmitJobRequest* request,
                                                       v1::Job* response) {
  std::string owner;
  const grpc::Status who = identify_writer(context, owner, "submit");
  return finish_on_io(context, who, [=, this] { return submit(owner, *request, *response); });
}

grpc::Status SimulationService::submit(const std::string& owner,
                                       const v1::SubmitJobRequest& request, v1::Job& response) {
  std::vector<FieldError> errors;
  check_text(errors, "request_id", request.request_id(), 0);
  check_text(errors, "name", request.name(), 0);
  for (const auto& [key, value] : request.labels()) {
    check_text(errors, "labels[\"" + key.substr(0, 64) + "\"]", key, 1);
    check_text(errors, "labels[\"" + key.substr(0, 64) + "\"]", value, 0);
  }
  if (!request.has_case_spec()) {
    errors.push_back({"case_spec", "is required"});
    return invalid_argument("invalid SubmitJobRequest", errors);
  }
  CaseCheck check = check_case(request.case_spec(), ctx_.options.case_base_dir, ctx_.options.limits,
                               ctx_.measured_throughput());
  check_start_state(owner, check);
  for (auto& v : check.violations) errors.push_back(std::move(v));
  if (!errors.empty()) return invalid_argument("invalid SubmitJobRequest", errors);

  // A full disk takes no new job: the reserve kept for recording failures must be back first.
  if (DiskReserve& reserve = ctx_.store.disk_reserve(); !reserve.room_for_new_jobs()) {
    const auto free = reserve.free_bytes();
    const std::string message =
        "the disk of the data directory " + ctx_.store.data_dir().string() + " is full (" +
        (free ? std::to_string(*free) : std::string("unknown")) +
        " bytes free); the server "
        "takes new jobs again once " +
        std::to_string(DiskReserve::kReserveBytes + DiskReserve::kFreeMargin +
                       DiskReserve::kNewJobRoom) +
        " bytes are free (delete finished jobs, or free space on that disk)";
    spdlog::warn("event=submit_refused reason=disk_full data={} free_bytes={}",
                 ctx_.store.data_dir().string(), free ? *free : 0);
    return resource_exhausted("disk", message);
  }

  if (ctx_.options.limits.max_queued_jobs > 0) {
    auto counts = ctx_.store.count_by_state();
    if (!counts) return from_store_error(counts.error());
    const std::int64_t queued = counts->at(JobState::kQueued);
    if (queued >= ctx_.options.limits.max_queued_jobs) {
      return resource_exhausted(
          "max_queued_jobs",
          "the queue is full: " + std::to_string(queued) + " jobs QUEUED, the server limit is " +
              std::to_string(ctx_.options.limits.max_queued_jobs) + " (max_queued_jobs)");
    }
  }

  SubmitSpec spec;
  spec.request_id = request.request_id();
  spec.owner = owner;
  spec.name = !request.name().empty()               ? request.name()
              : !request.case_spec().name().empty() ? request.case_spec().name()
                                                    : check.params.name;
  spec.labels = Labels(request.labels().begin(), request.labels().end());
  spec.case_json = casefile::case_to_json(request.case_spec());
  spec.start_job_id = check.params.start_state.job_id;

  JobRecord record;
  {
    std::lock_guard lock(submit_mutex_);
    auto submitted = ctx_.store.submit(spec);
    if (!submitted) {
      const StoreError& e = submitted.error();
      return from_store_error(e, e.code == ErrorCode::kAlreadyExists ? job_id_in(e.message) : "");
    }
    record = std::move(*submitted);
    auto first = ctx_.store.events(record.id, 1, 1);
    if (!first) return from_store_error(first.error(), record.id);
    if (first->empty()) {
      // A new job: its case.json artifact and the first event of its history.
      auto dir = ctx_.store.job_dir(record.id);
      if (!dir) return from_store_error(dir.error(), record.id);
      std::ofstream out(*dir / "case.json", std::ios::binary | std::ios::trunc);
      out << record.case_json;
      if (!out) {
        return grpc::Status(grpc::StatusCode::INTERNAL,
                            "cannot write " + (*dir / "case.json").string());
      }
      record_state_change(record.id, v1::JOB_STATE_UNSPECIFIED, v1::JOB_STATE_QUEUED,
                          "submitted by " + owner);
    }
  }
  if (ctx_.options.on_submit) ctx_.options.on_submit();
  response = job_message(record, true);
  return grpc::Status::OK;
}

void SimulationService::check_start_state(const std::string& owner, CaseCheck& check) {
  const params::StartStateParams& from = check.params.start_state;
  if (!check.case_valid || !from.enabled()) return;
  if (!from.checkpoint_path.empty()) {
    check.violations.push_back(
        {"case_spec.start_state.checkpoint_path",
         "the server reads no client paths, got \"" + from.checkpoint_path +
             "\"; give start_state.job_id of a job on this server, or run the case locally"});
    return;
  }
  auto source = ctx_.store.get(owner, from.job_id);
  if (!source) {
    check.violations.push_back(
        {"case_spec.start_state.job_id", "no job \"" + from.job_id + "\" of yours on this server"});
    return;
  }
  if (source->state == JobState::kFailed || source->state == JobState::kCancelled) {
    check.violations.push_back(
        {"case_spec.start_state.job_id",
         "job " + from.job_id + " ended " + std::string(job_state_name(source->state)) +
             " and left no final state; start from a SUCCEEDED, QUEUED or RUNNING job"});
    return;
  }
  for (FieldError& e :
       casefile::check_start_state(check.params, source->case_json, "job " + from.job_id))
    check.violations.push_back({"case_spec." + e.field, std::move(e.message)});
}

v1::Job SimulationService::job_message(const JobRecord& record, bool full) {
  std::int64_t position = 0;
  if (record.state == JobState::kQueued)
    if (auto p = ctx_.store.queue_position(record.id)) position = *p;
  return to_proto(record, full, static_cast<int>(position));
}

void SimulationService::record_state_change(const std::string& job_id, v1::JobState from,
                                            v1::JobState to, const std::string& message) {
  const v1::JobEvent event = make_state_change(from, to, message);
  auto seq =
      ctx_.store.append_event(job_id, std::string(kStateEventKind), event.SerializeAsString());
  if (seq) ctx_.hub.publish(job_id, *seq);
  const auto state = from_proto(to);
  if (state && is_terminal(*state)) ctx_.hub.close(job_id);
}

grpc::ServerUnaryReactor* SimulationService::GetJob(grpc::CallbackServerContext* context,
                                                    const v1::GetJobRequest* request,
                                                    v1::Job* response) {
  std::string owner;
  grpc::Status status = identify(context, owner);
  if (status.ok()) status = check_job_id(request->job_id());
  if (status.ok()) {
    auto job = ctx_.store.get(owner, request->job_id());
    if (job) {
      *response = job_message(*job, request->view() != v1::JOB_VIEW_BASIC);
      if (job->state == JobState::kRunning)
        if (auto frame = newest_frame(ctx_.hub, job->id)) {
          // Its scalars: the histograms and profiles are the stream's.
          frame->clear_profiles();
          frame->clear_agglomerate_size();
          frame->clear_agglomerate_mass();
          frame->clear_contact_time();
          frame->clear_cohesion_force();
          frame->clear_repulsion_force();
          *response->mutable_newest_frame() = *frame;
        }
    } else {
      status = from_store_error(job.error(), request->job_id());
    }
  }
  return finish_unary(context->DefaultReactor(), status);
}

grpc::ServerUnaryReactor* SimulationService::ListJobs(grpc::CallbackServerContext* context,
                                                      const v1::ListJobsRequest* request,
                                                      v1::ListJobsResponse* response) {
  std::string owner;
  grpc::Status status = identify(context, owner);
  if (status.ok()) status = list(owner, *request, *response);
  return finish_unary(context->DefaultReactor(), status);
}

grpc::Status SimulationService::list(const std::string& owner, const v1::ListJobsRequest& request,
                                     v1::ListJobsResponse& response) {
  std::vector<FieldError> errors;
  if (request.page_size() < 0) {
    errors.push_back({"page_size", "must be >= 0, got " + std::to_string(request.page_size())});
  }
  std::vector<JobState> states;
  for (int i = 0; i < request.states_size(); ++i) {
    const auto s = from_proto(request.states(i));
    if (!s) {
      errors.push_back({"states[" + std::to_string(i) + "]",
                        "must be a job state, got " + v1::JobState_Name(request.states(i))});
    } else if (std::find(states.begin(), states.end(), *s) == states.end()) {
      states.push_back(*s);
    }
  }
  const std::string hash = filter_hash(request);
  std::optional<ListCursor> cursor;
  if (!request.page_token().empty()) {
    cursor = decode_cursor(request.page_token(), hash);
    if (!cursor) {
      errors.push_back(
          {"page_token", "must be the next_page_token of a ListJobs call with the same filters"});
    }
  }
  if (!errors.empty()) return invalid_argument("invalid ListJobsRequest", errors);

  // The store pages oldest first; the contract lists newest first, so read every match.
  ListFilter filter;
  if (states.size() == 1) filter.state = states.front();
  filter.labels = Labels(request.label_selector().begin(), request.label_selector().end());
  std::vector<JobRecord> jobs;
  std::string token;
  do {
    auto page = ctx_.store.list(owner, filter, JobStore::kMaxPageSize, token);
    if (!page) {
      StoreError e = page.error();
      for (auto& f : e.fields) {
        if (f.field.starts_with("filter.labels")) f.field = "label_selector";
      }
      return from_store_error(e);
    }
    for (auto& j : page->jobs) {
      if (states.size() <= 1 || std::find(states.begin(), states.end(), j.state) != states.end()) {
        jobs.push_back(std::move(j));
      }
    }
    token = page->next_page_token;
  } while (!token.empty());
  std::sort(jobs.begin(), jobs.end(), newer);

  const int size = request.page_size() == 0 ? JobStore::kDefaultPageSize
                                            : std::min(request.page_size(), JobStore::kMaxPageSize);
  auto it = jobs.begin();
  if (cursor) {
    JobRecord key;
    key.created_ms = cursor->created_ms;
    key.id = cursor->id;
    it = std::upper_bound(jobs.begin(), jobs.end(), key, newer);
  }
  const bool full = request.view() == v1::JOB_VIEW_FULL;
  for (int n = 0; it != jobs.end() && n < size; ++it, ++n) {
    if (full) {
      auto whole = ctx_.store.get(owner, it->id);  // list() leaves the case out
      if (whole) *it = std::move(*whole);
    }
    *response.add_jobs() = job_message(*it, full);
  }
  if (it != jobs.end() && response.jobs_size() > 0) {
    const auto& last = response.jobs(response.jobs_size() - 1);
    ListCursor next;
    next.created_ms = google::protobuf::util::TimeUtil::TimestampToMilliseconds(last.create_time());
    next.id = last.id();
    response.set_next_page_token(encode_cursor(next, hash));
  }
  return grpc::Status::OK;
}

grpc::ServerUnaryReactor* SimulationService::CancelJob(grpc::CallbackServerContext* context,
                                                       const v1::CancelJobRequest* request,
                                                       v1::Job* response) {
  std::string owner;
  grpc::Status who = identify_writer(context, owner, "cancel");
  if (who.ok()) who = check_job_id(request->job_id());
  return finish_on_io(context, who,
                      [=, this] { return cancel(owner, request->job_id(), *response); });
}

grpc::Status SimulationService::cancel(const std::string& owner, const std::string& job_id,
                                       v1::Job& response) {
  auto job = ctx_.store.get(owner, job_id);
  if (!job) return from_store_error(job.error(), job_id);
  if (job->state == JobState::kCancelled) {
    response = job_message(*job, true);
    return grpc::Status::OK;
  }
  if (job->state == JobState::kSucceeded || job->state == JobState::kFailed) {
    return job_state_precondition(job_id, "job " + job_id + " is " +
                                              std::string(job_state_name(job->state)) +
                                              " and cannot be cancelled");
  }
  const std::string message = "cancelled by " + owner;
  auto after = ctx_.store.cancel(owner, job_id, message);
  if (!after) return from_store_error(after.error(), job_id);
  if (after->state == JobState::kCancelled) {
    record_state_change(job_id, v1::JOB_STATE_QUEUED, v1::JOB_STATE_CANCELLED, message);
  } else if (after->state == JobState::kRunning && ctx_.cancels != nullptr) {
    ctx_.cancels->request_stop(job_id);
  }
  response = job_message(*after, true);
  return grpc::Status::OK;
}

grpc::ServerUnaryReactor* SimulationService::DeleteJob(grpc::CallbackServerContext* context,
                                                       const v1::DeleteJobRequest* request,
                                                       v1::DeleteJobResponse*) {
  std::string owner;
  grpc::Status who = identify_writer(context, owner, "delete");
  if (who.ok()) who = check_job_id(request->job_id());
  return finish_on_io(context, who, [=, this] { return remove(owner, *request); });
}

grpc::Status SimulationService::remove(const std::string& owner,
                                       const v1::DeleteJobRequest& request) {
  const std::string& job_id = request.job_id();
  auto job = ctx_.store.get(owner, job_id);
  if (!job) return from_store_error(job.error(), job_id);
  if (!is_terminal(job->state)) {
    if (!request.force()) {
      return job_state_precondition(job_id, "job " + job_id + " is " +
                                                std::string(job_state_name(job->state)) +
                                                "; cancel it first or delete with force");
    }
    v1::Job cancelled;
    const grpc::Status status = cancel(owner, job_id, cancelled);
    if (!status.ok()) return status;
    if (cancelled.state() == v1::JOB_STATE_RUNNING) {
      remove_when_stopped(owner, job_id);
      return grpc::Status::OK;
    }
  }
  const StoreStatus removed = ctx_.store.remove(owner, job_id);
  if (!removed) return from_store_error(removed.error(), job_id);
  ctx_.hub.close(job_id);  // watchers look again and end with NOT_FOUND
  return grpc::Status::OK;
}

void SimulationService::remove_when_stopped(const std::string& owner, const std::string& job_id) {
  auto token = std::make_shared<std::atomic<std::int64_t>>(0);
  auto posted = std::make_shared<std::atomic<bool>>(false);
  ServiceContext* ctx = &ctx_;
  auto removal = [ctx, owner, job_id, token] {
    ctx->hub.unsubscribe(job_id, token->load());
    if (ctx->store.remove(owner, job_id)) ctx->hub.close(job_id);
  };
  auto post_once = [ctx, posted, removal] {
    if (!posted->exchange(true)) ctx->runner.post(removal);
  };
  token->store(ctx_.hub.subscribe(job_id, [post_once](std::int64_t, bool closed) {
    if (closed) post_once();
  }));
  if (ctx_.hub.closed(job_id)) post_once();
}

grpc::ServerUnaryReactor* SimulationService::ValidateCase(grpc::CallbackServerContext* context,
                                                          const v1::ValidateCaseRequest* request,
                                                          v1::ValidateCaseResponse* response) {
  std::string owner;
  const grpc::Status who = identify(context, owner);
  return finish_on_io(context, who, [=, this] { return validate(owner, *request, *response); });
}

grpc::Status SimulationService::validate(const std::string& owner,
                                         const v1::ValidateCaseRequest& request,
                                         v1::ValidateCaseResponse& response) {
  if (!request.has_case_spec()) {
    return invalid_argument("invalid ValidateCaseRequest", {{"case_spec", "is required"}});
  }
  CaseCheck check = check_case(request.case_spec(), ctx_.options.case_base_dir, ctx_.options.limits,
                               ctx_.measured_throughput());
  check_start_state(owner, check);
  for (const auto& v : check.violations) {
    auto* out = response.add_violations();
    out->set_field(v.field);
    out->set_description(v.message);
  }
  for (const auto& w : check.warnings) {
    auto* out = response.add_warnings();
    out->set_field(w.field);
    out->set_description(w.message);
  }
  if (check.cost) {
    const CaseCost& c = *check.cost;
    auto* e = response.mutable_estimate();
    e->set_dem_steps(c.dem_steps);
    e->set_particle_steps(c.particle_steps);
    e->set_memory_bytes(c.memory_bytes);
    e->set_wall_seconds_estimate(c.wall_seconds_estimate);
    e->set_throughput_particle_steps_per_s(c.throughput_particle_steps_per_s);
    e->set_throughput_measured(c.throughput_measured);
    e->set_estimate_basis(c.throughput_measured ? "measured throughput" : "built-in figure");
    if (ctx_.options.wall_estimate) {
      if (const auto seconds = ctx_.options.wall_estimate(check.params, c.particles);
          seconds && *seconds > 0.0) {
        e->set_wall_seconds_estimate(*seconds);
        e->set_throughput_particle_steps_per_s(static_cast<double>(c.particle_steps) / *seconds);
        e->set_throughput_measured(true);
        e->set_estimate_basis("cost model");
      }
    }
    e->set_particles(c.particles);
    e->set_cells(c.cells);
    e->set_output_bytes(c.output_bytes);
  }
  return grpc::Status::OK;
}

grpc::ServerUnaryReactor* SimulationService::GetServerInfo(grpc::CallbackServerContext* context,
                                                           const v1::GetServerInfoRequest*,
                                                           v1::ServerInfo* response) {
  std::string identity;
  grpc::Status status = identify(context, identity);
  if (status.ok()) status = info(identity, *response);
  return finish_unary(context->DefaultReactor(), status);
}

grpc::Status SimulationService::info(const std::string& identity, v1::ServerInfo& response) {
  auto counts = ctx_.store.count_by_state();
  if (!counts) return from_store_error(counts.error());
  response.set_version(HOTBED_VERSION);
  for (const auto& c : build_capabilities(ctx_.options.tls, auth_.requires_tokens())) {
    response.add_capabilities(c);
  }
  response.set_threads(ctx_.options.threads);
  response.set_max_concurrent(ctx_.options.max_concurrent);
  response.set_executor(ctx_.options.executor);
  response.set_queue_depth(static_cast<int>(counts->at(JobState::kQueued)));
  response.set_running(static_cast<int>(counts->at(JobState::kRunning)));
  response.set_measured_particle_steps_per_s(ctx_.measured_throughput());
  const CaseLimits& l = ctx_.options.limits;
  auto* limits = response.mutable_limits();
  limits->set_max_particles(l.max_particles);
  limits->set_max_simulated_time_s(l.max_simulated_time_s);
  limits->set_max_cells(l.max_cells);
  limits->set_max_output_bytes(l.max_output_bytes);
  limits->set_max_queued_jobs(l.max_queued_jobs);
  limits->set_max_dem_steps(l.max_dem_steps);
  *response.mutable_start_time() = google::protobuf::util::TimeUtil::MillisecondsToTimestamp(
      std::chrono::duration_cast<std::chrono::milliseconds>(start_time_.time_since_epoch())
          .count());
  response.set_caller_identity(identity);
  return grpc::Status::OK;
}

// ---------------------------------------------------------------------------------------------
// Streams

grpc::ServerWriteReactor<v1::JobEvent>* SimulationService::WatchJob(
    grpc::CallbackServerContext* context, const v1::WatchJobRequest* request) {
  std::string owner;
  grpc::Status status = identify(context, owner);
  if (status.ok()) status = check_job_id(request->job_id());
  if (!status.ok()) return WatchReactor::failed(status);
  auto job = ctx_.store.get(owner, request->job_id());
  if (!job) return WatchReactor::failed(from_store_error(job.error(), request->job_id()));
  const std::int64_t from_seq =
      request->from_seq() <= 1 ? 1 : static_cast<std::int64_t>(request->from_seq());
  if (from_seq > 1) {
    // from_seq may be at most the last seq + 1: event from_seq - 1 must exist.
    auto before = ctx_.store.events(request->job_id(), from_seq - 1, 1);
    if (!before) return WatchReactor::failed(from_store_error(before.error(), request->job_id()));
    if (before->empty() || (*before)[0].seq != from_seq - 1) {
      return WatchReactor::failed(grpc::Status(grpc::StatusCode::OUT_OF_RANGE,
                                               "from_seq " + std::to_string(from_seq) +
                                                   " is more than the last seq + 1 of job " +
                                                   request->job_id()));
    }
  }
  if (!ctx_.acquire_stream(owner)) {
    return WatchReactor::failed(
        resource_exhausted("streams", "too many open streams for " + owner + " or the server"));
  }
  return WatchReactor::start(ctx_, owner, request->job_id(), from_seq, is_terminal(job->state));
}

grpc::ServerWriteReactor<v1::ArtifactChunk>* SimulationService::FetchArtifact(
    grpc::CallbackServerContext* context, const v1::FetchArtifactRequest* request) {
  std::string owner;
  grpc::Status status = identify(context, owner);
  if (status.ok()) status = check_job_id(request->job_id());
  if (status.ok()) {
    std::vector<FieldError> errors;
    if (!is_artifact_name(request->name())) {
      errors.push_back({"name",
                        "must be results.h5, results.xmf, checkpoint.h5, case.json or log.txt, "
                        "got \"" +
                            request->name().substr(0, 64) + "\""});
    }
    if (request->offset() < 0) {
      errors.push_back({"offset", "must be >= 0, got " + std::to_string(request->offset())});
    }
    if (!errors.empty()) status = invalid_argument("invalid FetchArtifactRequest", errors);
  }
  if (!status.ok()) return FetchReactor::failed(status);
  auto job = ctx_.store.get(owner, request->job_id());
  if (!job) return FetchReactor::failed(from_store_error(job.error(), request->job_id()));
  if (artifact_needs_terminal(request->name()) && !is_terminal(job->state)) {
    return FetchReactor::failed(job_state_precondition(
        request->job_id(),
        "job " + request->job_id() + " is " + std::string(job_state_name(job->state)) + "; " +
            request->name() + " is served once it is " +
            state_list({JobState::kSucceeded, JobState::kFailed, JobState::kCancelled})));
  }
  auto dir = ctx_.store.job_dir(request->job_id());
  if (!dir) return FetchReactor::failed(from_store_error(dir.error(), request->job_id()));
  const std::filesystem::path file = *dir / request->name();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return FetchReactor::failed(job_not_found(
        request->job_id(), "job " + request->job_id() + " has no " + request->name()));
  }
  if (!ctx_.acquire_stream(owner)) {
    return FetchReactor::failed(
        resource_exhausted("streams", "too many open streams for " + owner + " or the server"));
  }
  return FetchReactor::start(ctx_, owner, request->job_id(), file, request->offset());
}

}  // namespace hotbed::server
