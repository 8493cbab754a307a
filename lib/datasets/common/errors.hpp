#pragma once
// A conversion fails on bad input data (DatasetError, exit 1) or a bad option value (UsageError of
// errors/errors.hpp, exit 2).
#include <stdexcept>

namespace slamfuse::datasets {

/// A bad or missing input; the message names the file. Tools print it once and exit 1.
class DatasetError : public std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace slamfuse::datasets
