#pragma once
// "Did you mean" suggestions for misspelt keys and plugin names.

#include <string>
#include <vector>

#include "mthrl/export.hpp"

namespace mthrl {

// The candidate closest to `word` by edit distance, if it is close enough to be a plausible typo
// (distance <= max(2, |word| / 3)); empty otherwise.
MTHRL_API std::string closest_match(const std::string& word,
                                    const std::vector<std::string>& candidates);

// "; did you mean 'lanes'?" when there is a close match, else "; expected one of: a, b, c" (or ""
// when there are no candidates). Appended to error messages.
MTHRL_API std::string suggestion(const std::string& word,
                                 const std::vector<std::string>& candidates);

}  // namespace mthrl
