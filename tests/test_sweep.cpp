// Sweeps: spec errors, determinism over threads and shards, sane blocking counts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/sweep.h"
#include "core/sweep_csv.h"
#include "core/sweep_spec.h"

namespace sidestep {
namespace {

using ::testing::HasSubstr;

const std::string kPaperSpec = std::string(SIDESTEP_SCENARIOS) + "/sweep-paper.toml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Joins its arguments (operator+ on temporaries trips a GCC 12 -Wrestrict false positive).
template <class... T>
std::string cat(const T&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

// A header for shard k of n of a sweep of `runs` runs of the paper spec, seed 1.
ShardHeader header_of(std::int64_t runs, int k = 1, int n = 1) {
  ShardHeader h;
  h.spec = "sweep-paper.toml", h.spec_hash = "0123456789abcdef", h.seed = 1;
  h.runs = runs, h.shard = k, h.shards = n;
  return h;
}

std::string csv_text(const std::vector<RunRecord>& records, const ShardHeader& h) {
  std::ostringstream out;
  write_sweep_csv(out, h, records, 2);
  return out.str();
}

SweepSpec paper_spec() {
  const SweepSpecLoad load = load_sweep_spec(kPaperSpec);
  EXPECT_TRUE(load.ok()) << load.error;
  return load.spec;
}

// Seven lines: a [sweep] table appended starts on line 8.
const char* kTwoAircraft = R"(name = "t"
[[aircraft]]
start = [10.0, -10.0]
target = [-10.0, 10.0]
[[aircraft]]
start = [0.0, -10.0]
target = [12.0, 4.0]
)";

std::string spec_error(const std::string& sweep_part) {
  const SweepSpecLoad load = parse_sweep_spec(std::string(kTwoAircraft) + sweep_part, "spec.toml");
  EXPECT_FALSE(load.ok());
  return load.error;
}

TEST(SweepSpec, ReadsTheDrawBoxes) {
  const SweepSpecLoad load = parse_sweep_spec(std::string(kTwoAircraft) +
                                                  "[sweep]\nseed = 9\nruns = 3\n"
                                                  "[[sweep.aircraft]]\nid = 1\n"
                                                  "target_x = [1.0, 2.0]\n",
                                              "spec.toml");
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.spec.seed, 9u);
  EXPECT_EQ(load.spec.runs, 3);
  ASSERT_EQ(load.spec.draws.size(), 1u);
  EXPECT_EQ(load.spec.draws[0].id, 1);
  EXPECT_DOUBLE_EQ(load.spec.draws[0].target_x->high, 2.0);
  EXPECT_FALSE(load.spec.draws[0].target_y.has_value());
}

TEST(SweepSpec, ErrorsNameFileLineAndKey) {
  EXPECT_THAT(spec_error(""), HasSubstr("spec.toml"));
  EXPECT_THAT(spec_error(""), HasSubstr("sweep: missing [sweep] table"));
  EXPECT_THAT(spec_error("[sweep]\nrunz = 3\n"), HasSubstr("spec.toml:9: sweep.runz: unknown key"));
  EXPECT_THAT(spec_error("[sweep]\nruns = 0\n"), HasSubstr("spec.toml:9: sweep.runs:"));
  EXPECT_THAT(spec_error("[sweep]\n[[sweep.aircraft]]\nid = 1\ntarget_x = [3.0, 1.0]\n"),
              HasSubstr("spec.toml:11: sweep.aircraft.0.target_x: expected finite [low, high]"));
  EXPECT_THAT(spec_error("[sweep]\n[[sweep.aircraft]]\nid = 2\n"),
              HasSubstr("spec.toml:10: sweep.aircraft.0.id: no such aircraft"));
  EXPECT_THAT(spec_error("[sweep]\n[[sweep.aircraft]]\nid = 0\ntarget_y = \"up\"\n"),
              HasSubstr("spec.toml:11: sweep.aircraft.0.target_y: expected [low, high]"));
  EXPECT_THAT(spec_error("[sweep]\n[[sweep.aircraft]]\nid = 0\n[[sweep.aircraft]]\nid = 0\n"),
              HasSubstr("sweep.aircraft.1.id: aircraft 0 is drawn twice"));
}

TEST(SweepSpec, ScenarioErrorsStillNameTheScenarioKey) {
  const SweepSpecLoad load =
      parse_sweep_spec(std::string(kTwoAircraft) + "[model]\nradius = -1.0\n[sweep]\n", "spec.toml");
  ASSERT_FALSE(load.ok());
  EXPECT_THAT(load.error, HasSubstr("spec.toml:9: model.radius"));
}

TEST(Sweep, DrawsStayInTheirBoxesAndDifferBetweenRuns) {
  const SweepSpec spec = paper_spec();
  const Scenario a = draw_encounter(spec, 0), b = draw_encounter(spec, 1);
  for (const AircraftDraw& d : spec.draws) {
    const Vec2 t = a.aircraft[static_cast<std::size_t>(d.id)].target;
    EXPECT_GE(t[0], d.target_x->low);
    EXPECT_LE(t[0], d.target_x->high);
    EXPECT_GE(t[1], d.target_y->low);
    EXPECT_LE(t[1], d.target_y->high);
  }
  EXPECT_NE(a.aircraft[1].target, b.aircraft[1].target);
  EXPECT_NE(a.sim.seed, b.sim.seed);
  EXPECT_EQ(a.aircraft[0].start, spec.base.aircraft[0].start);  // starts fixed
}

TEST(Sweep, SameRecordsWhateverTheThreadCount) {
  const SweepSpec spec = paper_spec();
  const std::string one = csv_text(run_sweep(spec, 0, 8, 1), header_of(8));
  EXPECT_EQ(one, csv_text(run_sweep(spec, 0, 8, 3), header_of(8)));
  EXPECT_EQ(one, csv_text(run_sweep(spec, 0, 8, 8), header_of(8)));
}

TEST(Sweep, ShardBlocksCoverEveryRunOnce) {
  for (std::int64_t runs : {0, 1, 7, 200}) {
    std::int64_t next = 0;
    for (int k = 1; k <= 4; ++k) {
      const RunBlock b = shard_block(runs, k, 4);
      EXPECT_EQ(b.first, next);
      next = b.last;
    }
    EXPECT_EQ(next, runs);
  }
}

TEST(Sweep, CsvReadsBackBitForBit) {
  const std::vector<RunRecord> records = run_sweep(paper_spec(), 3, 6, 2);
  const ShardHeader h = header_of(6, 2, 2);  // runs 3, 4, 5
  std::istringstream in(csv_text(records, h));
  const SweepCsvLoad back = read_sweep_csv(in, "x.csv");
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(csv_text(back.records, back.header), csv_text(records, h));
  const SweepSummary a = summarise(records), b = summarise(back.records);
  EXPECT_EQ(a.mean_saving, b.mean_saving);
  EXPECT_EQ(a.median_saving, b.median_saving);
  EXPECT_EQ(a.min_separation, b.min_separation);
}

TEST(Sweep, CsvErrorsNameLineAndColumn) {
  // Six header lines and the column names: the first run is line 8.
  std::istringstream in(csv_text(run_sweep(paper_spec(), 0, 1, 1), header_of(2)) + "1,2,x\n");
  const SweepCsvLoad back = read_sweep_csv(in, "x.csv");
  EXPECT_THAT(back.error, HasSubstr("x.csv:9: expected"));
}

TEST(Sweep, FilterOnlyBlocksSomeRunsAndOpinionsNone) {
  const SweepSummary s = summarise(run_sweep(paper_spec(), 0, 12, 2));
  EXPECT_GT(s.blocked_runs_filter_only, 0);
  EXPECT_EQ(s.blocked_runs_with_opinion, 0);
  EXPECT_EQ(s.safety_violations, 0);
  EXPECT_GT(s.mean_saving, 0.0);
}

// The command line end to end: 4 shards merged give the unsharded files exactly.
TEST(SweepCommand, FourShardsMergedEqualTheWholeSweep) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / cat("sidestep-shards-", ::getpid());
  fs::create_directories(dir);
  const std::string bin = std::string(SIDESTEP_BIN) + "/sidestep";
  const std::string common = " --runs 10 --seed 5 --quiet";
  auto sh = [](const std::string& cmd) { return std::system((cmd + " 2>/dev/null").c_str()); };
  ASSERT_EQ(sh(bin + " sweep " + kPaperSpec + common + " --threads 2 --csv " +
               (dir / "all.csv").string() + " --json " + (dir / "all.json").string()),
            0);
  std::string shards;
  for (int k = 1; k <= 4; ++k) {
    const std::string csv = (dir / cat("s", k, ".csv")).string();
    ASSERT_EQ(sh(bin + " sweep " + kPaperSpec + common + cat(" --threads 1 --shard ", k, "/4 --csv ", csv)),
              0);
    shards = csv + " " + shards;  // reversed order on purpose
  }
  ASSERT_EQ(sh(bin + " merge " + shards + "--quiet --csv " + (dir / "m.csv").string() +
               " --json " + (dir / "m.json").string()),
            0);
  EXPECT_EQ(read_text((dir / "m.csv").string()), read_text((dir / "all.csv").string()));
  EXPECT_EQ(read_text((dir / "m.json").string()), read_text((dir / "all.json").string()));
  EXPECT_NE(read_text((dir / "m.json").string()), "");
  // A missing shard is an error, not a smaller sweep.
  EXPECT_EQ(WEXITSTATUS(sh(bin + " merge " + (dir / "s1.csv").string() + " " +
                           (dir / "s3.csv").string() + " --quiet")),
            2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sidestep
