// The worker processes of --jobs (cli/worker_pool.hpp): outcomes in task
// order whatever the number of workers, two workers running at once, a
// thrown exception and a crashed worker reported for their task only.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "cli/worker_pool.hpp"
#include "support/fault_injection.hpp"

namespace dc::cli {
namespace {

using Status = TaskOutcome::Status;

// Each task's output names the task and the process that ran it.
std::string task_output(std::size_t k) {
  return "task " + std::to_string(k) + " " + std::string(k * 1000, 'x') + "\n";
}

class CliWorkerPool : public ::testing::Test {
 protected:
  void TearDown() override {
    testing::crash_worker_of_task(std::numeric_limits<std::size_t>::max());
  }
};

TEST_F(CliWorkerPool, OutcomesAreInTaskOrderForEveryNumberOfWorkers) {
  // Outputs up to 100 kB: more than a pipe holds, so the parent must read
  // while the workers write.
  const std::vector<TaskOutcome> one = run_in_workers(101, 1, task_output);
  for (const unsigned jobs : {2u, 3u, 7u, 200u}) {
    const std::vector<TaskOutcome> many = run_in_workers(101, jobs, task_output);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      EXPECT_EQ(many[k].status, Status::done) << jobs << " " << k;
      EXPECT_EQ(many[k].output, one[k].output) << jobs << " " << k;
      EXPECT_EQ(many[k].output, task_output(k));
    }
  }
  EXPECT_TRUE(run_in_workers(0, 2, task_output).empty());
}

TEST_F(CliWorkerPool, TasksRunInOtherProcessesWithJobsAboveOne) {
  const std::string parent = std::to_string(::getpid());
  const auto pid = [](std::size_t) { return std::to_string(::getpid()); };
  for (const TaskOutcome& o : run_in_workers(4, 2, pid)) EXPECT_NE(o.output, parent);
  for (const TaskOutcome& o : run_in_workers(4, 1, pid)) EXPECT_EQ(o.output, parent);
}

// Task k leaves its pid in `folder`/k and waits for the other task's file.
// Run one after the other, the first would wait in vain: a minute at most,
// so a failure is an answer, not a hang.
std::string meet_the_other_task(const std::filesystem::path& folder, std::size_t k) {
  const std::string pid = std::to_string(::getpid());
  std::ofstream(folder / std::to_string(k)) << pid;
  const auto other = folder / std::to_string(1 - k);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!std::filesystem::exists(other)) {
    if (std::chrono::steady_clock::now() > deadline) return pid + " alone";
    ::usleep(1000);
  }
  return pid + " met";
}

TEST_F(CliWorkerPool, TwoWorkersRunAtTheSameTime) {
  std::string name = (std::filesystem::temp_directory_path() / "derivcheck-workers-XXXXXX");
  ASSERT_NE(::mkdtemp(name.data()), nullptr);
  const std::filesystem::path folder = name;
  const std::vector<TaskOutcome> outcomes =
      run_in_workers(2, 2, [&](std::size_t k) { return meet_the_other_task(folder, k); });
  std::filesystem::remove_all(folder);
  ASSERT_EQ(outcomes.size(), 2u);
  const std::string parent = std::to_string(::getpid());
  for (const TaskOutcome& o : outcomes) {
    EXPECT_EQ(o.status, Status::done);
    EXPECT_EQ(o.output.substr(o.output.find(' ')), " met") << o.output;
    EXPECT_NE(o.output.substr(0, o.output.find(' ')), parent);
  }
  EXPECT_NE(outcomes[0].output, outcomes[1].output);  // two processes, two pids
}

TEST_F(CliWorkerPool, AnExceptionIsThatTasksInternalErrorWithAnyNumberOfWorkers) {
  const auto throwing = [](std::size_t k) -> std::string {
    if (k == 2) throw std::logic_error("the two checks disagree");
    return task_output(k);
  };
  for (const unsigned jobs : {1u, 2u}) {
    const std::vector<TaskOutcome> outcomes = run_in_workers(5, jobs, throwing);
    for (std::size_t k = 0; k < 5; ++k) {
      if (k == 2) {
        EXPECT_EQ(outcomes[k].status, Status::internal_error);
        EXPECT_EQ(outcomes[k].output, "the two checks disagree");
      } else {
        EXPECT_EQ(outcomes[k].status, Status::done);
        EXPECT_EQ(outcomes[k].output, task_output(k));
      }
    }
  }
}

TEST_F(CliWorkerPool, ACrashedWorkerIsReportedForItsTaskAndTheOthersFinish) {
  for (const std::size_t crashing : {std::size_t{0}, std::size_t{3}, std::size_t{8}}) {
    testing::crash_worker_of_task(crashing);
    const std::vector<TaskOutcome> outcomes = run_in_workers(9, 2, task_output);
    for (std::size_t k = 0; k < 9; ++k) {
      if (k == crashing) {
        EXPECT_EQ(outcomes[k].status, Status::crashed);
        EXPECT_EQ(crash_description(outcomes[k]).rfind("killed by signal 6 (", 0), 0u)
            << crash_description(outcomes[k]);
      } else {
        EXPECT_EQ(outcomes[k].status, Status::done) << crashing << " " << k;
        EXPECT_EQ(outcomes[k].output, task_output(k));
      }
    }
  }
}

}  // namespace
}  // namespace dc::cli
