#pragma once
// The two ways a conversion fails: bad input data, or a bad option value.
#include <stdexcept>

namespace slamfuse::datasets {

/// A bad or missing input; the message names the file. Tools print it once and exit 1.
class DatasetError : public std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// An option value the library refuses ("--sync-hz must be >= 0"); the message names the option. Tools
/// print it once as a usage error (exit 2).
class OptionError : public std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

} // namespace slamfuse::datasets
