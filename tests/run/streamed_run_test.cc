// Streamed runs (outputs.streaming): the tape leaves memory in chunks, and what a run writes is
// byte for byte what the same run writes from a tape held whole.
#include "cartpole/run/scenario_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path fresh_directory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// 140 s of the lab scenario: 140,001 rows, three chunks, noise, delay, a disturbance window.
std::vector<std::string> long_lab(const std::string& streaming) {
  return {"duration=140", "outputs.telemetry_decimation=7", "outputs.streaming=" + streaming};
}

TEST(StreamedRun, WritesTheSameBytesAsARunHeldInMemory) {
  const std::filesystem::path held = fresh_directory("streamed_run_held");
  const ScenarioRun whole = run_scenario(load_scenario("scenarios/lab.yaml", long_lab("never")));
  ASSERT_FALSE(whole.streamed);
  write_run_outputs(whole, held.string());

  const std::filesystem::path streamed_dir = fresh_directory("streamed_run_streamed");
  const CompiledScenario scenario = compile_scenario("scenarios/lab.yaml", long_lab("always"));
  ASSERT_TRUE(scenario->stream_tape);
  ASSERT_TRUE(scenario.layout().stream_tape);
  StreamedTelemetry telemetry(scenario, streamed_dir.string());
  size_t chunks = 0, rows = 0;
  const RowSink sink = telemetry.rows();
  const ScenarioRun streamed = run_scenario(scenario, nullptr, {}, nullptr, {}, [&](const Tape& chunk) {
    ++chunks;
    rows += chunk.rows();
    sink(chunk);
  });
  telemetry.commit();
  write_run_outputs(streamed, streamed_dir.string());

  EXPECT_TRUE(streamed.streamed);
  EXPECT_EQ(chunks, 3u);
  EXPECT_EQ(rows, 140001u);
  EXPECT_LE(streamed.result.tape.rows(), kStreamChunkRows + 1);  // memory: one chunk, not the run
  EXPECT_EQ(read(streamed_dir / "telemetry.csv"), read(held / "telemetry.csv"));
  EXPECT_EQ(read(streamed_dir / "metrics.json"), read(held / "metrics.json"));
  EXPECT_NE(read(streamed_dir / "run.json").find("\"streamed\": true"), std::string::npos);
}

TEST(StreamedRun, AnUncommittedStreamLeavesNoFile) {
  const std::filesystem::path dir = fresh_directory("streamed_run_abandoned");
  {
    StreamedTelemetry telemetry(compile_scenario("scenarios/lab.yaml", long_lab("always")), dir.string());
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(StreamedRun, LongRunsStreamByThemselvesAndHeldOnesAreBounded) {
  // 24 h at 1 ms: 21.3 GiB of tape in memory. auto streams it; never refuses it with the way out.
  const Scenario day = load_scenario("scenarios/lab.yaml", {"duration=86400"});
  EXPECT_TRUE(day.stream_tape);
  EXPECT_GT(day.tape_bytes, 8.0 * (1u << 30));
  EXPECT_FALSE(load_scenario("scenarios/lab.yaml").stream_tape);
  try {
    load_scenario("scenarios/lab.yaml", {"duration=86400", "outputs.streaming=never"});
    ADD_FAILURE() << "a 24 h tape in memory was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--set duration: duration = 86400 s at plant.dt = 0.001 s is 86400000 physics steps; the tape would need 21.3 GiB"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("or let the run stream (outputs.streaming: auto)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cartpole
