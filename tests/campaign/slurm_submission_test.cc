#include "src/campaign/slurm_submission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace cartpole {
namespace {

using ::testing::HasSubstr;

TEST(SlurmTimeLimit, AcceptsEverySbatchForm) {
  for (const char* time : {"0", "30", "100000", "5:30", "90:00", "1:00:00", "100:59:59", "2-0", "2-23", "1-12:30",
                           "7-23:59:59", "UNLIMITED", "unlimited", "infinite"}) {
    EXPECT_EQ(slurm_time_limit_problem(time), "") << time;
  }
}

TEST(SlurmTimeLimit, RefusesFieldsPastTheirRangeAndOtherText) {
  EXPECT_THAT(slurm_time_limit_problem("99:99:99"), HasSubstr("got '99:99:99' (minutes 99 is not below 60)"));
  EXPECT_THAT(slurm_time_limit_problem("1:00:60"), HasSubstr("(seconds 60 is not below 60)"));
  EXPECT_THAT(slurm_time_limit_problem("10:75"), HasSubstr("(seconds 75 is not below 60)"));
  EXPECT_THAT(slurm_time_limit_problem("3-24"), HasSubstr("(hours 24 is not below 24)"));
  EXPECT_THAT(slurm_time_limit_problem("3-10:60"), HasSubstr("(minutes 60 is not below 60)"));
  for (const char* time : {"", "soon", "1h", "-5", "1:2:3:4", "1-", "1-2-3", "1::2", "1:100", "1:00:00;id", "12345678901"}) {
    EXPECT_THAT(slurm_time_limit_problem(time),
                HasSubstr("expected a Slurm time limit: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS"))
        << time;
  }
}

}  // namespace
}  // namespace cartpole
