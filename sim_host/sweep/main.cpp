// SPDX-License-Identifier: Apache-2.0
// auv-sweep: Monte Carlo robustness campaigns of the closed loop (docs/sweep.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "auv/sim/cli.hpp"
#include "auv/sim/input_file.hpp"
#include "auv/sim/run.hpp"
#include "campaign.hpp"
#include "record.hpp"
#include "summary.hpp"

namespace {

using namespace auv;
using namespace auv::sweep;

constexpr int kExitBadInput = 2;
constexpr int kExitOutput = 1;
/// Most worker threads (a bound on a wrong --jobs, far above any machine this runs on).
constexpr unsigned kMaxJobs = 256;
/// Progress lines on stderr at most this often, s.
constexpr double kProgressIntervalS = 1.0;
/// Largest runs file summarize reads (1000-run campaigns are a few MB), and its longest line.
constexpr long kMaxRunsBytes = 1L << 30;
constexpr std::size_t kMaxRunsLine = 1U << 16;

void usage(std::FILE* f) {
  std::fprintf(f,
R"(usage: auv-sweep [options] CAMPAIGN          run a campaign (one JSON line per run)
       auv-sweep summarize [--json FILE] RUNS.jsonl...
                                             the summary of runs already made
       auv-sweep scenario CAMPAIGN CONDITION SEED_INDEX [POINT]
                                             print one run's scenario text (for auv-sim)

Runs every condition of the campaign file for every controller it names and every seed index,
each run a closed-loop case of the simulator, and writes one JSON line per run in a fixed order
(seed index, condition, sweep point, controller), whatever --jobs is. Format of campaign files,
of the JSON lines and the statistics: docs/sweep.md.

options (run):
  --jobs N        worker threads (default: the number of hardware threads)
  --out FILE      write the JSON lines to FILE (default: stdout)
  --seeds A:B     run only seed indices A .. B-1 (0 <= A < B <= seeds); the outputs of
                  consecutive ranges, concatenated, equal the whole campaign's
  --summary FILE  also write the summary as JSON to FILE and print its table on stderr
  --quiet         no progress lines on stderr
  -h, --help      this text
options (summarize):
  --json FILE     write the summary as JSON to FILE ('-': stdout, instead of the table)

exit status: 0 done (a run that diverged or did not start is a result: its status says so),
1 an output could not be written, 2 bad input (campaign, scenario value, option, runs file),
with one line naming the file and line.
)");
}

[[noreturn]] void badInput(const std::string& msg) {
  std::fprintf(stderr, "auv-sweep: error: %s\n", msg.c_str());
  std::exit(kExitBadInput);
}

std::uint64_t wholeArg(const std::string& v, const char* what) {
  if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
    badInput(std::string(what) + " needs a whole number, not '" + v + "'");
  return std::strtoull(v.c_str(), nullptr, 10);
}

// The value after flag argv[i] (the host programs' shared option cursor, sim/cli.hpp).
std::string needValue(int argc, char** argv, int& i) { return sim::ArgCursor{argc, argv, i, badInput}.value(argv[i]); }

bool writeText(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  return std::fclose(f) == 0 && ok;
}

int summarizeMode(int argc, char** argv) {
  std::string json_path;
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    } else if (a == "--json") {
      json_path = needValue(argc, argv, i);
      if (json_path.empty()) badInput("--json needs a file name");
    } else if (!a.empty() && a[0] == '-') {
      badInput("unknown option '" + a + "' (see --help)");
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) badInput("summarize needs at least one RUNS.jsonl file (see --help)");
  std::vector<Record> records;
  for (const std::string& path : files) {
    std::string error;
    std::FILE* f = sim::openInputFile(path, kMaxRunsBytes, "runs file", error);
    if (f == nullptr) badInput(error);
    sim::LineReader reader(f, kMaxRunsLine);
    std::string line;
    int lineno = 0;
    for (;;) {
      const sim::LineReader::Result res = reader.next(line);
      if (res == sim::LineReader::Result::kEnd) break;
      ++lineno;
      if (res == sim::LineReader::Result::kTooLong) badInput(path + ":" + std::to_string(lineno) + ": line too long");
      if (res == sim::LineReader::Result::kReadError) badInput(path + ": read error");
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      Record r;
      if (!parseJsonLine(line, r, error)) badInput(path + ":" + std::to_string(lineno) + ": " + error);
      records.push_back(r);
    }
  }
  const std::vector<Group> groups = summarize(records);
  if (json_path == "-") {
    std::fputs(summaryJson(groups).c_str(), stdout);
    return 0;
  }
  std::fputs(summaryTable(groups).c_str(), stdout);
  if (!json_path.empty() && !writeText(json_path, summaryJson(groups))) {
    std::fprintf(stderr, "auv-sweep: error: cannot write %s\n", json_path.c_str());
    return kExitOutput;
  }
  return 0;
}

Prepared loadPrepared(const std::string& path) {
  Campaign c;
  std::string error;
  if (!loadCampaign(path, c, error)) badInput(error);
  Prepared p;
  if (!prepare(c, p, error)) badInput(error);
  return p;
}

int scenarioMode(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "-h" || std::string(argv[i]) == "--help") return usage(stdout), 0;
  if (argc < 5 || argc > 6) badInput("scenario needs CAMPAIGN CONDITION SEED_INDEX [POINT] (see --help)");
  const Prepared p = loadPrepared(argv[2]);
  RunSpec spec;
  bool found = false;
  for (std::size_t i = 0; i < p.campaign.conditions.size(); ++i)
    if (p.campaign.conditions[i].name == argv[3]) spec.condition = i, found = true;
  if (!found) badInput(std::string(argv[2]) + ": no condition named '" + argv[3] + "'");
  spec.seed_index = wholeArg(argv[4], "SEED_INDEX");
  if (spec.seed_index >= p.campaign.seeds)
    badInput("SEED_INDEX must be below the campaign's seeds = " + std::to_string(p.campaign.seeds));
  if (argc == 6) spec.point = static_cast<std::size_t>(wholeArg(argv[5], "POINT"));
  if (spec.point >= pointCount(p.campaign.conditions[spec.condition]))
    badInput("POINT must be below the condition's " + std::to_string(pointCount(p.campaign.conditions[spec.condition])) +
             " sweep points");
  RunInput in;
  std::string error;
  if (!buildRun(p, spec, in, error)) badInput(error);
  std::fputs(in.text.c_str(), stdout);
  return 0;
}

struct Job {
  RunSpec spec;
  auv::LawKind law;
};

int runMode(int argc, char** argv) {
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::string out_path, summary_path, campaign_path;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> range;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    } else if (a == "--jobs") {
      const std::uint64_t n = wholeArg(needValue(argc, argv, i), "--jobs");
      if (n < 1 || n > kMaxJobs) badInput("--jobs must be in [1, " + std::to_string(kMaxJobs) + "]");
      jobs = static_cast<unsigned>(n);
    } else if (a == "--out") {
      out_path = needValue(argc, argv, i);
      if (out_path.empty()) badInput("--out needs a file name");
    } else if (a == "--summary") {
      summary_path = needValue(argc, argv, i);
      if (summary_path.empty()) badInput("--summary needs a file name");
    } else if (a == "--seeds") {
      const std::string v = needValue(argc, argv, i);
      const auto colon = v.find(':');
      if (colon == std::string::npos) badInput("--seeds needs A:B, not '" + v + "'");
      range = std::make_pair(wholeArg(v.substr(0, colon), "--seeds A"), wholeArg(v.substr(colon + 1), "--seeds B"));
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      badInput("unknown option '" + a + "' (see --help)");
    } else {
      if (!campaign_path.empty()) badInput("one campaign file at a time ('" + campaign_path + "' and '" + a + "')");
      campaign_path = a;
    }
  }
  if (campaign_path.empty()) badInput("no campaign file (see --help)");
  const Prepared p = loadPrepared(campaign_path);
  const Campaign& c = p.campaign;
  std::uint64_t first = 0, last = c.seeds;
  if (range) {
    first = range->first;
    last = range->second;
    if (!(first < last && last <= c.seeds))
      badInput("--seeds " + std::to_string(first) + ":" + std::to_string(last) + ": needs 0 <= A < B <= seeds = " +
               std::to_string(c.seeds));
  }
  // Every run's scenario is built and checked before the first run, so that a value a spread
  // draws out of range is an error at the start, not after hours.
  std::vector<Job> all;
  for (std::uint64_t s = first; s < last; ++s) {
    for (std::size_t ci = 0; ci < c.conditions.size(); ++ci) {
      for (std::size_t pt = 0; pt < pointCount(c.conditions[ci]); ++pt) {
        const RunSpec spec{ci, pt, s};
        RunInput in;
        std::string error;
        if (!buildRun(p, spec, in, error)) badInput(error);
        for (auv::LawKind l : c.laws) all.push_back({spec, l});
      }
    }
  }
  std::FILE* out = stdout;
  if (!out_path.empty() && (out = std::fopen(out_path.c_str(), "w")) == nullptr) {
    std::fprintf(stderr, "auv-sweep: error: cannot write %s\n", out_path.c_str());
    return kExitOutput;
  }

  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::optional<Record>> done(all.size());
  std::atomic<std::size_t> next{0};
  std::string worker_error;
  auto worker = [&]() {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= all.size()) return;
      RunInput in;
      std::string error;
      std::optional<Record> rec;
      if (buildRun(p, all[k].spec, in, error)) {
        const sim::CaseResult r = sim::runCase(in.scenario, all[k].law, c.scalar);
        rec = makeRecord(c.conditions[all[k].spec.condition].name, in.point, all[k].spec.point, all[k].spec.seed_index,
                         in.seed, in.drawn, r, in.scenario.control_period_s);
      }
      std::lock_guard<std::mutex> lock(mu);
      if (!rec) {
        worker_error = error;  // cannot happen: every run was built above
        next = all.size();
      } else {
        done[k] = std::move(rec);
      }
      cv.notify_one();
    }
  };
  const unsigned n_threads = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, all.size())));
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < n_threads; ++t) threads.emplace_back(worker);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start;
  std::vector<Record> records;
  bool write_ok = true;
  std::size_t written = 0;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  while (written < all.size()) {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return done[written].has_value() || !worker_error.empty(); });
    if (!worker_error.empty()) break;
    while (written < all.size() && done[written]) {
      const Record rec = *done[written];
      done[written].reset();
      ++written;
      lock.unlock();
      const std::string line = jsonLine(rec) + "\n";
      write_ok = std::fwrite(line.data(), 1, line.size(), out) == line.size() && write_ok;
      records.push_back(rec);
      lock.lock();
    }
    lock.unlock();
    const Clock::time_point now = Clock::now();
    if (!quiet && (seconds(now - last_progress) >= kProgressIntervalS || written == all.size())) {
      last_progress = now;
      const double el = seconds(now - start);
      const double rate = el > 0 ? static_cast<double>(written) / el : 0;
      const double eta = rate > 0 ? static_cast<double>(all.size() - written) / rate : 0;
      std::fprintf(stderr, "auv-sweep: %zu/%zu runs, %.1f runs/s, ETA %.0f s\n", written, all.size(), rate, eta);
    }
  }
  for (std::thread& t : threads) t.join();
  if (!worker_error.empty()) badInput(worker_error);
  const double elapsed = seconds(Clock::now() - start);
  if (out != stdout) write_ok = std::fclose(out) == 0 && write_ok;
  else write_ok = std::fflush(out) == 0 && write_ok;
  if (!write_ok) {
    std::fprintf(stderr, "auv-sweep: error: cannot write %s\n", out_path.empty() ? "stdout" : out_path.c_str());
    return kExitOutput;
  }
  if (!quiet)
    std::fprintf(stderr, "auv-sweep: %zu runs in %.1f s on %u threads (%.3f s wall per run)\n", all.size(), elapsed,
                 n_threads, all.empty() ? 0.0 : elapsed / static_cast<double>(all.size()));
  if (!summary_path.empty()) {
    const std::vector<Group> groups = summarize(records);
    std::fputs(summaryTable(groups).c_str(), stderr);
    if (!writeText(summary_path, summaryJson(groups))) {
      std::fprintf(stderr, "auv-sweep: error: cannot write %s\n", summary_path.c_str());
      return kExitOutput;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "summarize") return summarizeMode(argc, argv);
  if (argc >= 2 && std::string(argv[1]) == "scenario") return scenarioMode(argc, argv);
  return runMode(argc, argv);
}
