#include "ccsim/scenario/names.hpp"

#include <algorithm>

namespace ccsim::scenario {

std::vector<std::string> splitKeyPath(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : path) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool isIndexSegment(const std::string& segment) {
  return !segment.empty() && segment.find_first_not_of("0123456789") == std::string::npos;
}

std::size_t indexValue(const std::string& segment, std::size_t size) {
  // More digits than any list can have is out of range (std::stoul would throw std::out_of_range).
  return segment.size() > 9 ? size : std::stoul(segment);
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& name : names) {
    const int d = editDistance(word, name);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  const int allowed = std::max(2, static_cast<int>(word.size()) / 3);
  if (best.empty() || best_d > allowed) return "";
  return " (did you mean '" + best + "'?)";
}

}  // namespace ccsim::scenario
