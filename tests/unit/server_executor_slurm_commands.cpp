// What the Slurm executor says to Slurm and reads back: the batch script and its quoting, the
// sbatch line (the time-limit signal, one task, no Slurm requeue, the site's options), sbatch's
// job id, squeue's listing and which Slurm states have ended; and the command runner's exit
// codes, output and time limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "server/executor/command.h"
#include "server/executor/slurm_commands.h"

namespace hotbed::server {
namespace {

bool has(const std::vector<std::string>& args, const std::string& arg) {
  return std::find(args.begin(), args.end(), arg) != args.end();
}

SlurmOptions options() {
  SlurmOptions o;
  o.worker = "/opt/hotbed/bin/hotbed-worker";
  o.report_address = "login1:50051";
  o.threads_per_job = 4;
  return o;
}

WorkerLaunch launch() {
  WorkerLaunch l;
  l.job_id = "j-00c0ffee12345678";
  l.attempt = 2;
  l.job_dir = "/shared/hotbed/jobs/j-00c0ffee12345678";
  l.token_file = l.job_dir / "worker.token";
  return l;
}

TEST(SlurmCommands, ShellQuotingSurvivesQuotesAndSpaces) {
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("it's a bed"), "'it'\\''s a bed'");
  EXPECT_EQ(shell_quote(""), "''");
}

TEST(SlurmCommands, TheBatchScriptExecsTheWorkerWithTheAttemptsFlags) {
  WorkerLaunch l = launch();
  l.skip_frames_through = 4000;
  l.earlier_wall_seconds = 12.5;
  const std::string script = batch_script(options(), l);
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u) << script;
  // exec: the worker is the batch step's process, so Slurm's signals reach it.
  EXPECT_NE(script.find("exec '/opt/hotbed/bin/hotbed-worker'"), std::string::npos) << script;
  for (const char* part :
       {"--server 'login1:50051'", "--job 'j-00c0ffee12345678'", "--attempt '2'", "--threads '4'",
        "--token-file '/shared/hotbed/jobs/j-00c0ffee12345678/worker.token'",
        "--skip-frames-through '4000'", "--earlier-wall-seconds '12.5'"})
    EXPECT_NE(script.find(part), std::string::npos) << part << "\n" << script;
  EXPECT_EQ(script.find("--start-state"), std::string::npos) << "none given";
  EXPECT_EQ(script.find("--tls-ca"), std::string::npos) << "none given";
}

TEST(SlurmCommands, SbatchAsksForOneTaskTheCoresTheSignalAndNoSlurmRequeue) {
  SlurmOptions o = options();
  o.signal_lead_s = 90;
  o.partition = "cpu";
  o.account = "bedlab";
  o.time_limit = "2:00:00";
  o.extra_sbatch = {"--qos=long"};
  const auto args = sbatch_command(o, launch(), "/shared/job.sh");
  EXPECT_EQ(args.front(), "sbatch");
  EXPECT_EQ(args.back(), "/shared/job.sh");
  for (const char* arg : {"--parsable", "--job-name=hotbed-j-00c0ffee12345678", "--ntasks=1",
                          "--nodes=1", "--cpus-per-task=4", "--signal=B:USR1@90", "--no-requeue",
                          "--partition=cpu", "--account=bedlab", "--time=2:00:00", "--qos=long",
                          "--output=/shared/hotbed/jobs/j-00c0ffee12345678/slurm-%j.out"})
    EXPECT_TRUE(has(args, arg)) << arg;
  const auto plain = sbatch_command(options(), launch(), "/shared/job.sh");
  for (const auto& a : plain) {
    EXPECT_NE(a.rfind("--partition", 0), 0u) << "no partition unless given";
    EXPECT_NE(a.rfind("--time", 0), 0u) << "no time limit unless given";
  }
}

TEST(SlurmCommands, TheJobIdOfSbatchParsable) {
  EXPECT_EQ(parse_sbatch_job_id("123\n"), "123");
  EXPECT_EQ(parse_sbatch_job_id("4567;cluster2\n"), "4567");
  EXPECT_EQ(parse_sbatch_job_id("sbatch: warning: something\n89\n"), "89");
  EXPECT_FALSE(parse_sbatch_job_id(""));
  EXPECT_FALSE(parse_sbatch_job_id("Submitted batch job\n"));
}

TEST(SlurmCommands, SqueueLinesWithAndWithoutANode) {
  const auto entries = parse_squeue(
      "101|RUNNING|node07|hotbed-j-00c0ffee12345678\n"
      "102|PENDING|(null)|hotbed-j-1111111111111111\n"
      "garbage line\n"
      "|RUNNING|x|y\n"
      "103|COMPLETED|node08|other\n");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].slurm_id, "101");
  EXPECT_EQ(entries[0].state, "RUNNING");
  EXPECT_EQ(entries[0].node, "node07");
  EXPECT_EQ(entries[0].name, "hotbed-j-00c0ffee12345678");
  EXPECT_EQ(entries[1].node, "") << "no node while pending";
  EXPECT_EQ(entries[2].state, "COMPLETED");
  SlurmOptions o = options();
  o.user = "hotbed";
  const auto args = squeue_command(o);
  EXPECT_TRUE(has(args, "--user=hotbed"));
  EXPECT_TRUE(has(args, "--states=all"));
  EXPECT_TRUE(has(args, "--format=%i|%T|%N|%j"));
}

TEST(SlurmCommands, WhichStatesHaveEnded) {
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "PREEMPTED",
                        "OUT_OF_MEMORY", "BOOT_FAIL"})
    EXPECT_TRUE(slurm_state_ended(s)) << s;
  for (const char* s : {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED"})
    EXPECT_FALSE(slurm_state_ended(s)) << s;
  EXPECT_TRUE(is_transient_slurm_error(
      "sbatch: error: Batch job submission failed: Unable to contact slurm controller (connect "
      "failure)"));
  EXPECT_FALSE(is_transient_slurm_error(
      "sbatch: error: Batch job submission failed: Invalid partition name specified"));
}

TEST(Command, ExitCodeOutputAndErrorsAreKeptApart) {
  const auto r =
      run_command({"sh", "-c", "echo out; echo err >&2; exit 3"}, std::chrono::seconds(10));
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.describe("sh"), "sh exited 3: err");
  EXPECT_TRUE(run_command({"true"}, std::chrono::seconds(10)).ok());
}

TEST(Command, AHungProgramIsKilledAtTheLimit) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_command({"sleep", "30"}, std::chrono::milliseconds(200));
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(Command, AMissingProgramSaysSo) {
  const auto r = run_command({"no-such-program-hotbed"}, std::chrono::seconds(10));
  EXPECT_FALSE(r.started);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.describe("no-such-program-hotbed").find("could not be run"), std::string::npos);
}

}  // namespace
}  // namespace hotbed::server
