#pragma once
// What stops `ccsim sweep` and `ccsim sweep-merge` short of a result. The engine throws; app/ prints and picks the
// exit code (app/failure.hpp). Errors of the output directory are outputs::OutputDirError, as for every command.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ccsim::campaign {

// A campaign that cannot be run or merged: the command line asks for what the campaign does not have (usage), or the
// campaign file, a run's scenario or the shards are not valid (invalid). what() is the summary line; details() are
// the problems behind it, one a line (file:line: key: message), printed before it.
class CampaignError : public std::runtime_error {
 public:
  enum class Kind { Usage, Invalid };
  CampaignError(Kind kind, const std::string& summary, std::vector<std::string> details = {})
      : std::runtime_error(summary), kind_(kind), details_(std::move(details)) {}
  Kind kind() const { return kind_; }
  const std::vector<std::string>& details() const { return details_; }

 private:
  Kind kind_;
  std::vector<std::string> details_;
};

// The sweep stopped by a signal, its directory left consistent and resumable; what() says how to continue.
class SweepInterrupted : public std::runtime_error {
 public:
  SweepInterrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// "N problem(s)": the count of a CampaignError's details for its summary line.
inline std::string problems(std::size_t n) { return std::to_string(n) + (n == 1 ? " problem" : " problems"); }

}  // namespace ccsim::campaign
