// JobStore: submit/get/list with paging, idempotency, owner isolation, every transition,
// numbered events, claiming from several handles, crash recovery, deletion and bad inputs.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "hotbed/core/sha256.h"
#include "server/store/job_store.h"

namespace hotbed::server {
namespace {

namespace fs = std::filesystem;
using S = JobState;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const FieldError* field(const StoreError& e, const std::string& name) {
  const auto it = std::find_if(e.fields.begin(), e.fields.end(),
                               [&](const FieldError& f) { return f.field == name; });
  return it == e.fields.end() ? nullptr : &*it;
}

std::string case_json(int n) { return R"({"name": "case )" + std::to_string(n) + R"("})"; }

SubmitSpec spec(const std::string& owner, int n, const std::string& request_id = "") {
  return SubmitSpec{request_id, owner, "job " + std::to_string(n), {}, case_json(n), {}};
}

class JobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "hotbed-store-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    dir_ = root_ / "data";  // not there yet: open() creates it
    store_ = open_store();
  }
  void TearDown() override {
    store_.reset();
    fs::remove_all(root_);
  }

  std::unique_ptr<JobStore> open_store() {
    auto s = JobStore::open(dir_);
    EXPECT_TRUE(s.ok()) << s.error().to_string();
    return s.ok() ? std::move(*s) : nullptr;
  }

  JobRecord submit(const SubmitSpec& s) {
    auto r = store_->submit(s);
    EXPECT_TRUE(r.ok()) << r.error().to_string();
    return r.ok() ? *r : JobRecord{};
  }

  // A fresh job of `owner` brought into `state` the way the server would.
  JobRecord job_in(S state, const std::string& owner = "alice") {
    JobRecord job = submit(spec(owner, ++counter_));
    if (state == S::kQueued) return job;
    auto running = store_->transition(job.id, S::kQueued, S::kRunning, "claimed");
    EXPECT_TRUE(running.ok()) << running.error().to_string();
    if (state == S::kRunning) return *running;
    auto done = store_->transition(job.id, S::kRunning, state, "done");
    EXPECT_TRUE(done.ok()) << done.error().to_string();
    return done.ok() ? *done : job;
  }

  fs::path root_, dir_;
  std::unique_ptr<JobStore> store_;
  int counter_ = 0;
};

TEST_F(JobStoreTest, OpensTheDatabaseInWalModeWithItsSchemaVersion) {
  ASSERT_TRUE(store_);
  EXPECT_TRUE(fs::exists(dir_ / "hotbed.db"));
  EXPECT_TRUE(fs::is_directory(dir_ / "jobs"));
  EXPECT_EQ(store_->data_dir(), dir_);
  auto version = store_->schema_version();
  ASSERT_TRUE(version.ok());
  EXPECT_EQ(*version, 4);
  SQLite::Database db(dir_ / "hotbed.db", SQLite::OPEN_READONLY);
  EXPECT_EQ(db.execAndGet("PRAGMA journal_mode").getString(), "wal");
  EXPECT_EQ(db.execAndGet("SELECT MAX(version) FROM schema_version").getInt(), 4);
  // Reopening is no migration.
  store_.reset();
  store_ = open_store();
  EXPECT_EQ(*store_->schema_version(), 4);
  EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM schema_version").getInt(), 4);
}

TEST_F(JobStoreTest, RefusesADatabaseFromANewerServer) {
  store_.reset();
  {
    SQLite::Database db(dir_ / "hotbed.db", SQLite::OPEN_READWRITE);
    db.exec("INSERT INTO schema_version (version, applied_ms) VALUES (99, 0)");
  }
  auto s = JobStore::open(dir_);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInternal);
  EXPECT_TRUE(contains(s.error().message, "99")) << s.error().message;
}

TEST_F(JobStoreTest, SubmitThenGetReturnsEverything) {
  const auto before = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
  const Labels labels = {{"sweep", "T=393"}, {"quote\"key", "line\nbreak"}, {"ü", "∆"}};
  const JobRecord job = submit({"req-1", "alice", "hot bed", labels, case_json(1), {}});
  EXPECT_TRUE(is_job_id(job.id)) << job.id;
  EXPECT_EQ(job.state, S::kQueued);
  EXPECT_EQ(job.case_hash, sha256_hex(case_json(1)));
  EXPECT_GE(job.created_ms, before);
  EXPECT_FALSE(job.started_ms);
  EXPECT_FALSE(job.ended_ms);
  EXPECT_EQ(job.attempts, 0);

  auto got = store_->get("alice", job.id);
  ASSERT_TRUE(got.ok()) << got.error().to_string();
  EXPECT_EQ(got->id, job.id);
  EXPECT_EQ(got->request_id, "req-1");
  EXPECT_EQ(got->owner, "alice");
  EXPECT_EQ(got->name, "hot bed");
  EXPECT_EQ(got->labels, labels);
  EXPECT_EQ(got->case_json, case_json(1));
  EXPECT_EQ(got->created_ms, job.created_ms);

  auto missing = store_->get("alice", "j-0000000000000000");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  EXPECT_TRUE(contains(missing.error().message, "j-0000000000000000"));
}

TEST_F(JobStoreTest, SubmitIsIdempotentPerOwnerAndRequestId) {
  const JobRecord first = submit(spec("alice", 1, "req-1"));
  const JobRecord again = submit(spec("alice", 1, "req-1"));
  EXPECT_EQ(again.id, first.id);

  auto other_case = store_->submit(spec("alice", 2, "req-1"));
  ASSERT_FALSE(other_case.ok());
  EXPECT_EQ(other_case.error().code, ErrorCode::kAlreadyExists);
  EXPECT_TRUE(contains(other_case.error().message, "req-1")) << other_case.error().message;

  // The key is per owner; an empty key never deduplicates.
  EXPECT_NE(submit(spec("bob", 1, "req-1")).id, first.id);
  EXPECT_NE(submit(spec("alice", 1)).id, submit(spec("alice", 1)).id);
  EXPECT_EQ((*store_->count_by_state())[S::kQueued], 4);

  // Still the same job after it ran.
  ASSERT_TRUE(store_->transition(first.id, S::kQueued, S::kRunning, "").ok());
  EXPECT_EQ(submit(spec("alice", 1, "req-1")).id, first.id);
}

TEST_F(JobStoreTest, ListsThreePagesOfTwoWithoutGapOrDuplicate) {
  std::vector<std::string> ids;
  for (int i = 0; i < 6; ++i) {
    ids.push_back(submit(spec("alice", i)).id);
    submit(spec("bob", 100 + i));  // interleaved jobs of another owner
  }
  std::vector<std::string> seen;
  std::string token;
  int pages = 0;
  do {
    auto page = store_->list("alice", {}, 2, token);
    ASSERT_TRUE(page.ok()) << page.error().to_string();
    EXPECT_EQ(page->jobs.size(), 2u);
    for (const auto& j : page->jobs) {
      seen.push_back(j.id);
      EXPECT_EQ(j.owner, "alice");
      EXPECT_TRUE(j.case_json.empty());  // summaries only
      EXPECT_FALSE(j.case_hash.empty());
    }
    token = page->next_page_token;
    ++pages;
  } while (!token.empty() && pages < 10);
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(seen, ids);  // creation order, each once

  // Page size 0 is the default; too large is capped.
  auto all = store_->list("alice", {}, 0, "");
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->jobs.size(), 6u);
  EXPECT_TRUE(all->next_page_token.empty());
  EXPECT_TRUE(store_->list("alice", {}, 1 << 30, "").ok());
}

TEST_F(JobStoreTest, JobsSubmittedWhilePagingAppearAtTheEnd) {
  for (int i = 0; i < 3; ++i) submit(spec("alice", i));
  auto first = store_->list("alice", {}, 2, "");
  ASSERT_TRUE(first.ok());
  const JobRecord late = submit(spec("alice", 9));
  auto second = store_->list("alice", {}, 2, first->next_page_token);
  ASSERT_TRUE(second.ok());
  ASSERT_EQ(second->jobs.size(), 2u);
  EXPECT_EQ(second->jobs[1].id, late.id);
}

TEST_F(JobStoreTest, ListFiltersByStateAndLabels) {
  const JobRecord a = submit({"", "alice", "a", {{"sweep", "1"}, {"t", "393"}}, case_json(1), {}});
  const JobRecord b = submit({"", "alice", "b", {{"sweep", "1"}, {"t", "403"}}, case_json(2), {}});
  submit({"", "alice", "c", {{"sweep", "2"}}, case_json(3), {}});
  ASSERT_TRUE(store_->transition(b.id, S::kQueued, S::kRunning, "").ok());

  auto ids = [&](const ListFilter& f) {
    std::vector<std::string> out;
    auto page = store_->list("alice", f, 0, "");
    EXPECT_TRUE(page.ok()) << page.error().to_string();
    if (page.ok()) {
      for (const auto& j : page->jobs) out.push_back(j.id);
    }
    return out;
  };
  EXPECT_EQ(ids({std::nullopt, {{"sweep", "1"}}}), (std::vector{a.id, b.id}));
  EXPECT_EQ(ids({std::nullopt, {{"sweep", "1"}, {"t", "403"}}}), (std::vector{b.id}));
  EXPECT_EQ(ids({S::kQueued, {{"sweep", "1"}}}), (std::vector{a.id}));
  EXPECT_EQ(ids({S::kRunning, {}}), (std::vector{b.id}));
  EXPECT_TRUE(ids({std::nullopt, {{"sweep", "3"}}}).empty());
  EXPECT_TRUE(ids({S::kFailed, {}}).empty());
}

TEST_F(JobStoreTest, OtherOwnersCannotSeeCancelDeleteOrListAJob) {
  const JobRecord job = submit(spec("alice", 1, "req"));
  const auto same_as_absent = [&](const StoreError& e) {
    EXPECT_EQ(e.code, ErrorCode::kNotFound);
    // Word for word what an id that does not exist gets: nothing reveals the job.
    EXPECT_EQ(e.message, "job \"" + job.id + "\" not found");
  };
  auto got = store_->get("bob", job.id);
  ASSERT_FALSE(got.ok());
  same_as_absent(got.error());
  auto cancelled = store_->cancel("bob", job.id, "by bob");
  ASSERT_FALSE(cancelled.ok());
  same_as_absent(cancelled.error());
  auto removed = store_->remove("bob", job.id);
  ASSERT_FALSE(removed.ok());
  same_as_absent(removed.error());
  auto listed = store_->list("bob", {}, 0, "");
  ASSERT_TRUE(listed.ok());
  EXPECT_TRUE(listed->jobs.empty());
  // bob's own request_id space is separate: no ALREADY_EXISTS hint about alice's "req".
  EXPECT_TRUE(store_->submit(spec("bob", 2, "req")).ok());

  auto still = store_->get("alice", job.id);
  ASSERT_TRUE(still.ok());
  EXPECT_EQ(still->state, S::kQueued);
  EXPECT_FALSE(still->cancel_requested);
}

TEST_F(JobStoreTest, EveryLegalTransitionSucceedsAndEveryOtherFailsNamingBothStates) {
  for (const S from : kAllJobStates) {
    for (const S to : kAllJobStates) {
      const JobRecord job = job_in(from);
      ASSERT_EQ(job.state, from);
      auto r = store_->transition(job.id, from, to, "why");
      const std::string what =
          std::string(job_state_name(from)) + " -> " + std::string(job_state_name(to));
      if (allowed(from, to)) {
        ASSERT_TRUE(r.ok()) << what << ": " << r.error().to_string();
        EXPECT_EQ(r->state, to) << what;
        EXPECT_EQ(r->message, "why");
        EXPECT_EQ(r->error, to == S::kFailed ? "why" : "") << what;
        EXPECT_EQ(r->ended_ms.has_value(), is_terminal(to)) << what;
        EXPECT_TRUE(to == S::kCancelled || r->started_ms.has_value()) << what;
        EXPECT_EQ(store_->get("alice", job.id)->state, to);
      } else {
        ASSERT_FALSE(r.ok()) << what;
        EXPECT_EQ(r.error().code, ErrorCode::kFailedPrecondition) << what;
        EXPECT_TRUE(contains(r.error().message, std::string(job_state_name(from))))
            << r.error().message;
        EXPECT_TRUE(contains(r.error().message, std::string(job_state_name(to))))
            << r.error().message;
        EXPECT_EQ(store_->get("alice", job.id)->state, from) << what;  // unchanged
      }
    }
  }
}

TEST_F(JobStoreTest, TransitionFromAStateTheJobIsNotInFails) {
  const JobRecord job = job_in(S::kRunning);
  auto r = store_->transition(job.id, S::kQueued, S::kCancelled, "");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(contains(r.error().message, "is RUNNING, not QUEUED")) << r.error().message;
  EXPECT_TRUE(contains(r.error().message, "CANCELLED")) << r.error().message;
  // RUNNING -> QUEUED belongs to requeue_running alone.
  auto back = store_->transition(job.id, S::kRunning, S::kQueued, "");
  ASSERT_FALSE(back.ok());
  EXPECT_TRUE(contains(back.error().message, "RUNNING -> QUEUED")) << back.error().message;
  auto unknown = store_->transition("j-00000000000000ff", S::kQueued, S::kRunning, "");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
}

TEST_F(JobStoreTest, CancelStopsAQueuedJobAndFlagsARunningOne) {
  const JobRecord queued = job_in(S::kQueued);
  auto c = store_->cancel("alice", queued.id, "not needed");
  ASSERT_TRUE(c.ok()) << c.error().to_string();
  EXPECT_EQ(c->state, S::kCancelled);
  EXPECT_TRUE(c->ended_ms);
  EXPECT_TRUE(store_->cancel("alice", queued.id, "again").ok());  // retries are fine

  const JobRecord running = job_in(S::kRunning);
  auto flagged = store_->cancel("alice", running.id, "stop it");
  ASSERT_TRUE(flagged.ok());
  EXPECT_EQ(flagged->state, S::kRunning);
  EXPECT_TRUE(flagged->cancel_requested);
  // The worker sees the flag once its run returns and ends the job.
  auto ended = store_->transition(running.id, S::kRunning, S::kCancelled, "stopped");
  ASSERT_TRUE(ended.ok());
  EXPECT_EQ(ended->state, S::kCancelled);

  const JobRecord done = job_in(S::kSucceeded);
  auto late = store_->cancel("alice", done.id, "");
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(contains(late.error().message, "SUCCEEDED")) << late.error().message;
}

TEST_F(JobStoreTest, EventsAreNumberedFromOneAndReplayFromAnySeq) {
  const JobRecord a = job_in(S::kRunning);
  const JobRecord b = job_in(S::kRunning);
  constexpr int kEvents = 25;
  for (int i = 1; i <= kEvents; ++i) {
    const std::string payload = std::string("frame\0", 6) + std::to_string(i);  // binary-safe
    auto seq = store_->append_event(a.id, "frame", payload);
    ASSERT_TRUE(seq.ok()) << seq.error().to_string();
    EXPECT_EQ(*seq, i);
    if (i % 5 == 0) {
      EXPECT_EQ(*store_->append_event(b.id, "log", ""), i / 5);  // numbered per job
    }
  }
  auto all = store_->events(a.id, 0, 1000);
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all->size(), static_cast<std::size_t>(kEvents));
  for (int i = 0; i < kEvents; ++i) {
    EXPECT_EQ((*all)[i].seq, i + 1);
    EXPECT_EQ((*all)[i].kind, "frame");
    EXPECT_EQ((*all)[i].payload, std::string("frame\0", 6) + std::to_string(i + 1));
    EXPECT_GT((*all)[i].time_ms, 0);
  }
  // A watcher reconnecting after every few events: resume at last seen + 1.
  for (int chunk : {1, 3, 7}) {
    std::vector<std::int64_t> seqs;
    std::int64_t next = 1;
    for (;;) {
      auto part = store_->events(a.id, next, chunk);
      ASSERT_TRUE(part.ok());
      if (part->empty()) break;
      for (const auto& e : *part) seqs.push_back(e.seq);
      next = part->back().seq + 1;
    }
    ASSERT_EQ(seqs.size(), static_cast<std::size_t>(kEvents)) << "chunk " << chunk;
    for (int i = 0; i < kEvents; ++i) EXPECT_EQ(seqs[i], i + 1);
  }
  auto tail = store_->events(a.id, 20, 1000);
  ASSERT_TRUE(tail.ok());
  ASSERT_EQ(tail->size(), 6u);
  EXPECT_EQ(tail->front().seq, 20);
  EXPECT_TRUE(store_->events(a.id, kEvents + 1, 10)->empty());
  auto empty_payload = store_->events(b.id, 1, 1);
  ASSERT_TRUE(empty_payload.ok());
  ASSERT_EQ(empty_payload->size(), 1u);
  EXPECT_EQ((*empty_payload)[0].payload, "");

  auto unknown = store_->events("j-00000000000000ff", 0, 10);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(store_->append_event("j-00000000000000ff", "log", "x").error().code,
            ErrorCode::kNotFound);
}

TEST_F(JobStoreTest, ConcurrentAppendsOnTwoHandlesGetDistinctConsecutiveSeqs) {
  const JobRecord job = job_in(S::kRunning);
  auto other = open_store();
  ASSERT_TRUE(other);
  constexpr int kPerThread = 40;
  std::vector<std::int64_t> seqs_a, seqs_b;
  auto append = [&](JobStore* s, std::vector<std::int64_t>* out) {
    for (int i = 0; i < kPerThread; ++i) {
      auto seq = s->append_event(job.id, "frame", "x");
      EXPECT_TRUE(seq.ok()) << seq.error().to_string();
      if (seq.ok()) out->push_back(*seq);
    }
  };
  {
    std::jthread t1(append, store_.get(), &seqs_a);
    std::jthread t2(append, other.get(), &seqs_b);
  }
  std::set<std::int64_t> all(seqs_a.begin(), seqs_a.end());
  all.insert(seqs_b.begin(), seqs_b.end());
  EXPECT_EQ(all.size(), 2u * kPerThread);
  EXPECT_EQ(*all.begin(), 1);
  EXPECT_EQ(*all.rbegin(), 2 * kPerThread);
  EXPECT_TRUE(std::is_sorted(seqs_a.begin(), seqs_a.end()));
}

TEST_F(JobStoreTest, NextQueuedClaimsTheOldestAndNeverTheSameJobTwice) {
  EXPECT_FALSE(store_->next_queued()->has_value());
  std::vector<std::string> ids;
  for (int i = 0; i < 4; ++i) ids.push_back(submit(spec(i % 2 ? "bob" : "alice", i)).id);
  ASSERT_TRUE(store_->cancel("alice", ids[2], "").ok());  // cancelled jobs are skipped
  std::vector<std::string> claimed;
  for (;;) {
    auto next = store_->next_queued();
    ASSERT_TRUE(next.ok()) << next.error().to_string();
    if (!next->has_value()) break;
    const JobRecord& job = **next;
    EXPECT_EQ(job.state, S::kRunning);
    EXPECT_EQ(job.attempts, 1);
    EXPECT_TRUE(job.started_ms);
    EXPECT_EQ(job.case_json, case_json(std::stoi(job.name.substr(4))));
    claimed.push_back(job.id);
  }
  EXPECT_EQ(claimed, (std::vector{ids[0], ids[1], ids[3]}));
}

TEST_F(JobStoreTest, TwoThreadsOnTwoHandlesClaimEveryJobExactlyOnce) {
  constexpr int kJobs = 60;
  std::set<std::string> submitted;
  for (int i = 0; i < kJobs; ++i) submitted.insert(submit(spec("alice", i)).id);
  auto other = open_store();
  ASSERT_TRUE(other);
  std::vector<std::string> claimed_a, claimed_b;
  auto claim = [](JobStore* s, std::vector<std::string>* out) {
    for (;;) {
      auto next = s->next_queued();
      EXPECT_TRUE(next.ok()) << next.error().to_string();
      if (!next.ok() || !next->has_value()) return;
      out->push_back((*next)->id);
    }
  };
  {
    std::jthread t1(claim, store_.get(), &claimed_a);
    std::jthread t2(claim, other.get(), &claimed_b);
  }
  std::multiset<std::string> all(claimed_a.begin(), claimed_a.end());
  all.insert(claimed_b.begin(), claimed_b.end());
  EXPECT_EQ(all.size(), static_cast<std::size_t>(kJobs));
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()), submitted);  // and no duplicates
  EXPECT_EQ((*store_->count_by_state())[S::kRunning], kJobs);
}

TEST_F(JobStoreTest, AbandonedRunningJobIsRequeuedOnReopenWithNothingLost) {
  const JobRecord done = job_in(S::kSucceeded);
  const JobRecord waiting = job_in(S::kQueued);
  auto claimed = store_->next_queued();
  ASSERT_TRUE(claimed.ok() && claimed->has_value());
  const JobRecord running = **claimed;
  ASSERT_EQ(running.id, waiting.id);
  ASSERT_TRUE(store_->update_progress(running.id, {500, 1000, 0.5, 1.0}).ok());
  ASSERT_EQ(*store_->append_event(running.id, "frame", "f1"), 1);
  const JobRecord cancelling = job_in(S::kRunning);
  ASSERT_TRUE(store_->cancel("alice", cancelling.id, "stop").ok());
  const JobRecord fresh = submit(spec("alice", 77));

  store_.reset();  // the server goes away with jobs RUNNING
  store_ = open_store();
  ASSERT_TRUE(store_);
  auto requeued = store_->requeue_running();
  ASSERT_TRUE(requeued.ok()) << requeued.error().to_string();
  ASSERT_EQ(requeued->size(), 1u);
  EXPECT_EQ((*requeued)[0].id, running.id);
  EXPECT_EQ((*requeued)[0].state, S::kQueued);
  EXPECT_EQ((*requeued)[0].progress.step, 500);  // where its checkpoint left off
  EXPECT_EQ(store_->get("alice", cancelling.id)->state, S::kCancelled);
  EXPECT_EQ(store_->get("alice", done.id)->state, S::kSucceeded);
  EXPECT_EQ(store_->get("alice", fresh.id)->state, S::kQueued);
  EXPECT_EQ(store_->events(running.id, 1, 10)->size(), 1u);
  EXPECT_TRUE(store_->requeue_running()->empty());  // once is enough

  // The requeued job is older than the fresh one, so it runs first, as a second attempt.
  auto again = store_->next_queued();
  ASSERT_TRUE(again.ok() && again->has_value());
  EXPECT_EQ((*again)->id, running.id);
  EXPECT_EQ((*again)->attempts, 2);
  EXPECT_EQ((*again)->started_ms, running.started_ms);
  EXPECT_EQ(*store_->append_event(running.id, "frame", "f2"), 2);  // numbering goes on
}

TEST_F(JobStoreTest, ProcessKilledMidTransactionLosesOnlyWhatWasUncommitted) {
  const JobRecord before = submit(spec("alice", 1));
  store_.reset();  // no connection carried across fork

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The dying server: claims a job, reports, submits another, then is killed in the middle
    // of a write.
    auto s = JobStore::open(dir_);
    if (!s.ok()) _exit(2);
    auto next = (*s)->next_queued();
    if (!next.ok() || !next->has_value()) _exit(3);
    if (!(*s)->append_event((**next).id, "frame", "f1").ok()) _exit(4);
    if (!(*s)->submit(spec("alice", 2, "req-2")).ok()) _exit(5);
    SQLite::Database raw(dir_ / "hotbed.db", SQLite::OPEN_READWRITE);
    raw.exec("BEGIN IMMEDIATE");
    raw.exec("UPDATE jobs SET state = 'SUCCEEDED'");
    raw.exec("DELETE FROM job_events");
    kill(getpid(), SIGKILL);
    _exit(6);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  ASSERT_EQ(WTERMSIG(status), SIGKILL);

  store_ = open_store();
  ASSERT_TRUE(store_);
  auto running = store_->get("alice", before.id);
  ASSERT_TRUE(running.ok());
  EXPECT_EQ(running->state, S::kRunning);
  EXPECT_EQ(store_->events(before.id, 1, 10)->size(), 1u);
  auto second = store_->submit(spec("alice", 2, "req-2"));  // it was committed: same job
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->state, S::kQueued);
  EXPECT_EQ(store_->list("alice", {}, 0, "")->jobs.size(), 2u);
  auto requeued = store_->requeue_running();
  ASSERT_TRUE(requeued.ok());
  ASSERT_EQ(requeued->size(), 1u);
  EXPECT_EQ((*requeued)[0].id, before.id);
}

TEST_F(JobStoreTest, RemoveDeletesRowsEventsAndTheJobDirectory) {
  const JobRecord job = job_in(S::kSucceeded);
  ASSERT_TRUE(store_->append_event(job.id, "log", "done").ok());
  auto dir = store_->job_dir(job.id);
  ASSERT_TRUE(dir.ok());
  EXPECT_EQ(*dir, dir_ / "jobs" / job.id);
  EXPECT_TRUE(fs::is_directory(*dir));
  std::ofstream(*dir / "results.h5") << "data";
  fs::create_directories(*dir / "sub");

  ASSERT_TRUE(store_->remove("alice", job.id).ok());
  EXPECT_FALSE(fs::exists(*dir));
  EXPECT_EQ(store_->get("alice", job.id).error().code, ErrorCode::kNotFound);
  EXPECT_EQ(store_->events(job.id, 0, 10).error().code, ErrorCode::kNotFound);
  EXPECT_EQ(store_->remove("alice", job.id).error().code, ErrorCode::kNotFound);
  SQLite::Database db(dir_ / "hotbed.db", SQLite::OPEN_READONLY);
  SQLite::Statement q(db, "SELECT COUNT(*) FROM job_events WHERE job_id = ?");
  q.bind(1, job.id);
  ASSERT_TRUE(q.executeStep());
  EXPECT_EQ(q.getColumn(0).getInt(), 0);

  // A queued job may go; a running one must be cancelled and end first.
  EXPECT_TRUE(store_->remove("alice", job_in(S::kQueued).id).ok());
  const JobRecord running = job_in(S::kRunning);
  auto refused = store_->remove("alice", running.id);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(contains(refused.error().message, "RUNNING"));
  EXPECT_TRUE(store_->get("alice", running.id).ok());
}

TEST_F(JobStoreTest, OrphanDirectoriesAreSweptAndOthersKept) {
  const JobRecord job = job_in(S::kQueued);
  ASSERT_TRUE(store_->job_dir(job.id).ok());
  fs::create_directories(dir_ / "jobs" / "j-00000000000000aa");  // no such job
  fs::create_directories(dir_ / "jobs" / "notes");               // not a job's name
  auto swept = store_->remove_orphan_dirs();
  ASSERT_TRUE(swept.ok()) << swept.error().to_string();
  EXPECT_EQ(*swept, 1);
  EXPECT_TRUE(fs::exists(dir_ / "jobs" / job.id));
  EXPECT_FALSE(fs::exists(dir_ / "jobs" / "j-00000000000000aa"));
  EXPECT_TRUE(fs::exists(dir_ / "jobs" / "notes"));
}

TEST_F(JobStoreTest, ProgressOfARunningJob) {
  const JobRecord job = job_in(S::kRunning);
  ASSERT_TRUE(store_->update_progress(job.id, {10, 100, 0.01, 0.1, 3.5e6}).ok());
  const JobRecord got = *store_->get("alice", job.id);
  EXPECT_EQ(got.progress.step, 10);
  EXPECT_EQ(got.progress.total_steps, 100);
  EXPECT_DOUBLE_EQ(got.progress.simulated_time_s, 0.01);
  EXPECT_DOUBLE_EQ(got.progress.end_time_s, 0.1);
  EXPECT_DOUBLE_EQ(got.progress.particle_steps_per_s, 3.5e6) << "status shows the live rate";

  auto queued = store_->update_progress(job_in(S::kQueued).id, {1, 2, 0, 0});
  ASSERT_FALSE(queued.ok());
  EXPECT_EQ(queued.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(contains(queued.error().message, "QUEUED"));
  auto negative = store_->update_progress(job.id, {-1, 100, 0, 0});
  ASSERT_FALSE(negative.ok());
  ASSERT_TRUE(field(negative.error(), "progress.step"));
  EXPECT_TRUE(contains(field(negative.error(), "progress.step")->message, "-1"));
}

TEST_F(JobStoreTest, CountsEveryState) {
  job_in(S::kQueued);
  job_in(S::kQueued);
  job_in(S::kRunning);
  job_in(S::kFailed);
  job_in(S::kCancelled, "bob");
  auto counts = store_->count_by_state();
  ASSERT_TRUE(counts.ok());
  EXPECT_EQ(counts->size(), kAllJobStates.size());
  EXPECT_EQ((*counts)[S::kQueued], 2);
  EXPECT_EQ((*counts)[S::kRunning], 1);
  EXPECT_EQ((*counts)[S::kSucceeded], 0);
  EXPECT_EQ((*counts)[S::kFailed], 1);
  EXPECT_EQ((*counts)[S::kCancelled], 1);
}

TEST_F(JobStoreTest, BadInputsNameTheFieldAndTheValue) {
  auto expect_field = [](const StoreError& e, const std::string& name, const std::string& part) {
    EXPECT_EQ(e.code, ErrorCode::kInvalidArgument) << e.to_string();
    const FieldError* f = field(e, name);
    ASSERT_TRUE(f) << "no " << name << " in " << e.to_string();
    EXPECT_TRUE(contains(f->message, part)) << name << ": " << f->message;
  };
  // Several problems at once are all reported.
  auto bad = store_->submit({std::string(300, 'r'), "", "", {{"", "v"}}, "", {}});
  ASSERT_FALSE(bad.ok());
  expect_field(bad.error(), "owner", "must not be empty, got \"\"");
  expect_field(bad.error(), "request_id", "300 bytes");
  expect_field(bad.error(), "labels", "keys must not be empty");
  expect_field(bad.error(), "case_json", "must not be empty");
  auto not_json = store_->submit({"", "alice", "", {}, "{nope", {}});
  ASSERT_FALSE(not_json.ok());
  expect_field(not_json.error(), "case_json", "\"{nope\"");
  auto not_object = store_->submit({"", "alice", "", {}, "[1, 2]", {}});
  ASSERT_FALSE(not_object.ok());
  expect_field(not_object.error(), "case_json", "must be a JSON object, got array");

  expect_field(store_->get("", "j-0000000000000000").error(), "owner", "\"\"");
  expect_field(store_->get("alice", "../../etc").error(), "job_id", "\"../../etc\"");
  expect_field(store_->get("alice", "j-ABCDEF0123456789").error(), "job_id", "ABCDEF");
  expect_field(store_->list("alice", {}, -1, "").error(), "page_size", "got -1");
  expect_field(store_->list("alice", {}, 2, "bogus").error(), "page_token", "\"bogus\"");
  expect_field(store_->list("", {}, 2, "").error(), "owner", "\"\"");
  expect_field(store_->cancel("alice", "x", "").error(), "job_id", "\"x\"");
  expect_field(store_->remove("", "j-0000000000000000").error(), "owner", "\"\"");
  expect_field(store_->transition("j-1", S::kQueued, S::kRunning, "").error(), "job_id", "\"j-1\"");
  expect_field(store_->job_dir("../x").error(), "job_id", "\"../x\"");
  const JobRecord job = job_in(S::kRunning);
  expect_field(store_->append_event(job.id, "", "x").error(), "kind", "\"\"");
  expect_field(store_->events(job.id, -3, 10).error(), "from_seq", "got -3");
  expect_field(store_->events(job.id, 0, 0).error(), "limit", "got 0");
  // The single-problem summary names it too.
  EXPECT_TRUE(contains(store_->list("alice", {}, -1, "").error().message, "page_size"));
}

TEST_F(JobStoreTest, OpenFailsWithAnErrorWhenTheDirectoryCannotBeMade) {
  std::ofstream(root_ / "file") << "x";
  auto s = JobStore::open(root_ / "file" / "data");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInternal);
  EXPECT_TRUE(contains(s.error().message, "file")) << s.error().message;
  EXPECT_EQ(JobStore::open("").error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace hotbed::server

namespace hotbed::server {
namespace {

// A job claimed the way an executor claims it (attempt 1), placed on a Slurm job.
JobRecord claimed_and_placed(JobStore& store) {
  auto claimed = store.next_queued();
  EXPECT_TRUE(claimed.ok() && claimed->has_value());
  const JobRecord job = **claimed;
  EXPECT_TRUE(store.place(job.id, "4242", sha256_hex("secret")).ok());
  return job;
}

std::vector<ReportedEvent> reported(int first, int count) {
  std::vector<ReportedEvent> events;
  for (int i = first; i < first + count; ++i) events.push_back({"log", "e" + std::to_string(i)});
  return events;
}

TEST_F(JobStoreTest, ReportedEventsSentAgainAreStoredOnceAndInOrder) {
  submit(spec("alice", 1));
  const JobRecord job = claimed_and_placed(*store_);
  auto first = store_->append_reported(job.id, 1, 1, reported(1, 3));
  ASSERT_TRUE(first.ok()) << first.error().to_string();
  EXPECT_EQ(first->acknowledged_seq, 3);
  EXPECT_EQ(first->stored.size(), 3u);
  // The reply was lost: the worker sends 2…5 again; only 4 and 5 are new.
  auto again = store_->append_reported(job.id, 1, 2, reported(2, 4));
  ASSERT_TRUE(again.ok()) << again.error().to_string();
  EXPECT_EQ(again->acknowledged_seq, 5);
  ASSERT_EQ(again->stored.size(), 2u);
  EXPECT_EQ(again->stored[0].payload, "e4");
  EXPECT_EQ(again->stored[0].seq, 4);
  // Everything already stored: nothing new, the acknowledgement stands.
  auto old = store_->append_reported(job.id, 1, 1, reported(1, 2));
  ASSERT_TRUE(old.ok());
  EXPECT_EQ(old->acknowledged_seq, 5);
  EXPECT_TRUE(old->stored.empty());
  auto events = store_->events(job.id, 1, 100);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ((*events)[i].payload, "e" + std::to_string(i + 1));
}

TEST_F(JobStoreTest, AReportedBatchThatWouldLeaveAGapIsRefused) {
  submit(spec("alice", 1));
  const JobRecord job = claimed_and_placed(*store_);
  ASSERT_TRUE(store_->append_reported(job.id, 1, 1, reported(1, 2)).ok());
  auto gap = store_->append_reported(job.id, 1, 4, reported(4, 1));
  ASSERT_FALSE(gap.ok());
  EXPECT_EQ(gap.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(contains(gap.error().message, "send from 3")) << gap.error().message;
  EXPECT_EQ(store_->events(job.id, 1, 100)->size(), 2u);
}

TEST_F(JobStoreTest, AWorkerOfAnEarlierAttemptOrOfAnEndedJobIsRefused) {
  submit(spec("alice", 1));
  const JobRecord job = claimed_and_placed(*store_);
  ASSERT_TRUE(store_->append_reported(job.id, 1, 1, reported(1, 2)).ok());
  // Lost, requeued and claimed again: attempt 2 numbers its events from 1 anew.
  auto requeued = store_->requeue(job.id, "requeued: the Slurm job ended");
  ASSERT_TRUE(requeued.ok()) << requeued.error().to_string();
  EXPECT_EQ(requeued->state, S::kQueued);
  EXPECT_EQ(requeued->message, "requeued: the Slurm job ended");
  auto again = store_->next_queued();
  ASSERT_TRUE(again.ok() && again->has_value());
  EXPECT_EQ((*again)->attempts, 2);
  EXPECT_TRUE((*again)->placement.executor_job_id.empty()) << "a new attempt has no placement";
  auto stale = store_->append_reported(job.id, 1, 3, reported(3, 1));
  ASSERT_FALSE(stale.ok());
  EXPECT_EQ(stale.error().code, ErrorCode::kFailedPrecondition);
  auto fresh = store_->append_reported(job.id, 2, 1, reported(10, 1));
  ASSERT_TRUE(fresh.ok()) << fresh.error().to_string();
  EXPECT_EQ(fresh->acknowledged_seq, 1);
  EXPECT_EQ(fresh->stored.at(0).seq, 3) << "the job's own numbering goes on";
  ASSERT_TRUE(store_->transition(job.id, S::kRunning, S::kSucceeded, "done").ok());
  auto late = store_->append_reported(job.id, 2, 2, reported(11, 1));
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().code, ErrorCode::kFailedPrecondition);
  auto not_running = store_->requeue(job.id, "x");
  ASSERT_FALSE(not_running.ok());
  EXPECT_EQ(not_running.error().code, ErrorCode::kFailedPrecondition);
}

TEST_F(JobStoreTest, APlacementIsReadBackWithTheJobAndItsWorkerCredentials) {
  submit(spec("alice", 1));
  const JobRecord job = claimed_and_placed(*store_);
  ASSERT_TRUE(store_->set_node(job.id, "node07").ok());
  auto record = store_->get("alice", job.id);
  ASSERT_TRUE(record.ok());
  EXPECT_EQ(record->placement.executor_job_id, "4242");
  EXPECT_EQ(record->placement.node, "node07");
  auto credentials = store_->worker_credentials(job.id);
  ASSERT_TRUE(credentials.ok());
  EXPECT_EQ(credentials->token_sha256, sha256_hex("secret"));
  EXPECT_EQ(credentials->attempt, 1);
  EXPECT_EQ(credentials->state, S::kRunning);
  auto running = store_->running_jobs();
  ASSERT_TRUE(running.ok());
  ASSERT_EQ(running->size(), 1u);
  EXPECT_EQ(running->front().placement.executor_job_id, "4242");
  auto anyone = store_->find(job.id);
  ASSERT_TRUE(anyone.ok());
  EXPECT_EQ(anyone->owner, "alice");
  EXPECT_EQ(store_->place(job.id, "", "x").error().code, ErrorCode::kInvalidArgument);
  ASSERT_TRUE(store_->transition(job.id, S::kRunning, S::kFailed, "x").ok());
  EXPECT_EQ(store_->place(job.id, "1", "x").error().code, ErrorCode::kFailedPrecondition);
}

}  // namespace
}  // namespace hotbed::server
