// The reading side of the log reader process (engine/log/src/process_reader.cpp, compiled here against a fake reader,
// CCSIM_LOG_WRITER, tests/log/fake_writers/killed_by_segv.sh): a reader that is killed is a LogError naming the file
// and the signal, and the process that asked goes on.
#include <gtest/gtest.h>

#include <string>

#include "ccsim/log/run_log.hpp"

using namespace ccsim;

TEST(LogReaderContract, AReaderKilledByASignalIsALogError) {
  try {
    (void)log::readLogProcess("/some/run/log.h5");
    ADD_FAILURE() << "a killed reader gave a log";
  } catch (const log::LogError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/some/run/log.h5: the log reader was killed by signal 11"), std::string::npos) << what;
    EXPECT_NE(what.find("damaged or crafted file"), std::string::npos) << what;
  }
}
