// The messages of campaign worker processes: a record survives the trip bit for bit, and a
// damaged message is refused with what is wrong, never trusted.
#include "src/campaign/worker_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

std::string refusal(const std::string& bytes) {
  try {
    parse_worker_message(bytes, "worker 7");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << bytes;
  return "";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WorkerProtocol, ARecordTravelsBitForBit) {
  RunRecord record;
  record.index = 12;
  record.configuration = "compare";
  record.seed = 18446744073709551557ull;  // above the int64 range
  record.status = "fell";
  record.message = "pole fell at t = 1.25 s \"quoted\"\n";
  record.wall_time = 0.1 + 0.2;
  record.metrics = {{"theta_rms", 0.1 + 0.2},
                    {"negative_zero", -0.0},
                    {"smallest", std::numeric_limits<double>::denorm_min()},
                    {"infinite", std::numeric_limits<double>::infinity()},
                    {"not_a_number", std::nan("")},
                    {"settling_time", std::nullopt}};
  const RunRecord back = run_record_from_json(parse_worker_message(framed_worker_message(run_record_json(record)), "w"), "w");
  EXPECT_EQ(back.index, record.index);
  EXPECT_EQ(back.configuration, record.configuration);
  EXPECT_EQ(back.seed, record.seed);
  EXPECT_EQ(back.status, record.status);
  EXPECT_EQ(back.message, record.message);
  EXPECT_TRUE(same_bits(back.wall_time, record.wall_time));
  ASSERT_EQ(back.metrics.size(), record.metrics.size());
  for (size_t i = 0; i < record.metrics.size(); ++i) {
    EXPECT_EQ(back.metrics[i].first, record.metrics[i].first);
    ASSERT_EQ(back.metrics[i].second.has_value(), record.metrics[i].second.has_value()) << record.metrics[i].first;
    if (record.metrics[i].second) {
      EXPECT_TRUE(same_bits(*back.metrics[i].second, *record.metrics[i].second)) << i;
    }
  }
}

TEST(WorkerProtocol, MessagesCrossASocketAndItsEndIsNotAMessage) {
  int ends[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, ends), 0);
  write_worker_message(ends[0], {{"run", 3}, {"compare", false}}, "peer");
  write_worker_message(ends[0], {{"ready", true}}, "peer");
  ::close(ends[0]);
  EXPECT_EQ(read_worker_message(ends[1], "peer")->at("run"), 3);
  EXPECT_EQ(read_worker_message(ends[1], "peer")->at("ready"), true);
  EXPECT_FALSE(read_worker_message(ends[1], "peer").has_value());
  ::close(ends[1]);
}

TEST(WorkerProtocol, AMessageCutShortIsAnErrorNotItsEnd) {
  int ends[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, ends), 0);
  const std::string whole = framed_worker_message({{"status", "completed"}});
  ASSERT_EQ(::write(ends[0], whole.data(), whole.size() - 3), static_cast<ssize_t>(whole.size() - 3));
  ::close(ends[0]);
  try {
    read_worker_message(ends[1], "worker 9");
    ADD_FAILURE() << "a truncated message was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("worker 9: its message ends after"));
  }
  ::close(ends[1]);
}

TEST(WorkerProtocol, DamagedFramesAreRefused) {
  EXPECT_THAT(refusal("CPW2 2\n{}"), HasSubstr("worker 7: its message does not begin with 'CPW1 <length>'"));
  EXPECT_THAT(refusal("CPW1 5\n{}"), HasSubstr("its message's length '5' is not the 2 bytes that follow"));
  EXPECT_THAT(refusal("CPW1 x\n{}"), HasSubstr("length 'x'"));
  EXPECT_THAT(refusal("CPW1 2\n[]"), HasSubstr("worker 7: its message is not a JSON object"));
  EXPECT_THAT(refusal("CPW1 2\n{]"), HasSubstr("not a JSON object"));
}

TEST(WorkerProtocol, ARecordWithAFieldMissingOrOfTheWrongTypeIsRefused) {
  nlohmann::json good = run_record_json(RunRecord{});
  auto refused = [](const nlohmann::json& message) {
    try {
      run_record_from_json(message, "worker 7");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(good), "accepted");
  nlohmann::json m = good;
  m.erase("status");
  EXPECT_EQ(refused(m), "worker 7: its message has no field 'status'");
  m = good;
  m["passed"] = 1;
  EXPECT_THAT(refused(m), HasSubstr("field 'passed' is number"));
  m = good;
  m["wall_time"] = "3ff0";
  EXPECT_THAT(refused(m), HasSubstr("worker 7: wall_time: expected the 16 hex digits of a double, got '3ff0'"));
  m = good;
  m["metrics"] = nlohmann::json::array({nlohmann::json::array({"theta_rms", 0.5})});
  EXPECT_THAT(refused(m), HasSubstr("field 'metrics': expected [name, bits or null] pairs"));
  m = good;
  m["seed"] = -4;
  EXPECT_THAT(refused(m), HasSubstr("field 'seed' is negative"));
}

}  // namespace
}  // namespace cartpole
