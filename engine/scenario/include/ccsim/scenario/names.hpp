#pragma once
// Key paths ("system.target.velocity_mps.0") and the names in them, shared by the scenario's overrides (compose.cpp),
// the campaigns' dispersed keys, and the did-you-mean of every unknown name (scenario keys and values, campaign keys,
// summary keys, tolerance keys).
#include <string>
#include <vector>

namespace ccsim::scenario {

// The segments of a key path, split on '.': "a.b.0" gives {"a", "b", "0"}; "a..b" keeps the empty segment (the
// callers report it).
std::vector<std::string> splitKeyPath(const std::string& path);

// A segment that indexes a list: digits only. Its value, for a list of `size` items, is an index only when below
// `size`; indexValue gives `size` (out of range) for more digits than any list can have.
bool isIndexSegment(const std::string& segment);
std::size_t indexValue(const std::string& segment, std::size_t size);

// Levenshtein edit distance.
int editDistance(const std::string& a, const std::string& b);

// " (did you mean 'NAME'?)" for the name of `names` nearest to `word`, when within max(2, |word| / 3) edits; else "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& names);

}  // namespace ccsim::scenario
