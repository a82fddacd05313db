// SUMO's own words in the message of its failure (sumo/failure.hpp).
#include "sumo/failure.hpp"

#include <gtest/gtest.h>

namespace ergopark::sumo {
namespace {

TEST(SumoFailureMessage, TheFirstErrorThenDistinctOthersAndTheLastLine) {
  const std::string printed =
      "Loading net-file from 'x.net.xml' ... done (3ms).\n"
      "Warning: Vehicle 'v1' has no valid route.\n"
      "Warning: Vehicle 'v1' has no valid route.\n"
      "Error: unterminated start tag 'broken'\n"
      " In file 'x.net.xml'\n"
      " At line/column 8/5.\n"
      "Quitting (on error).\n";
  EXPECT_EQ(failure_message(printed, "Process Error", "/tmp/l.log"),
            "Error: unterminated start tag 'broken' In file 'x.net.xml' At line/column 8/5. | "
            "then: Warning: Vehicle 'v1' has no valid route. | last: Quitting (on error). | "
            "full log (with SUMO's options): /tmp/l.log");
}

TEST(SumoFailureMessage, AtMostFourMoreAreShownAndTheRestCounted) {
  std::string printed;
  for (int i = 0; i < 8; ++i) printed += "Warning: w" + std::to_string(i) + "\n";
  printed += "Error: e\n";
  EXPECT_EQ(failure_message(printed, "x", ""),
            "Error: e | then: Warning: w0 | Warning: w1 | Warning: w2 | Warning: w3 | 4 more error and warning lines");
}

TEST(SumoFailureMessage, WithoutSumosWordsTheExceptionSpeaks) {
  EXPECT_EQ(failure_message("", "connection refused", ""), "connection refused");
  EXPECT_EQ(failure_message("Quitting (on error).\n", "Process Error", "/tmp/l.log"),
            "Process Error | last: Quitting (on error). | full log (with SUMO's options): /tmp/l.log");
}

}  // namespace
}  // namespace ergopark::sumo
