#pragma once
// Helpers shared by the tests: temporary files, the data folder, running tools, streams in memory.
#include <cstddef>
#include <string>
#include <vector>

namespace slamfuse::test {

/// A fresh folder under the build tree, removed at exit of the test process.
std::string temp_dir();
/// The real dataset slices: $SLAM_DATA, else ../shared/data beside the source tree.
std::string data_dir();
/// Path of a built tool, e.g. bin("slam-convert").
std::string bin(const std::string& tool);

struct Run {
    int exit_code = -1;
    std::string out, err;
};
/// Runs a bash command (stdin from /dev/null), capturing stdout and stderr.
Run sh(const std::string& command);

std::vector<std::byte> read_file(const std::string& path);
void write_file(const std::string& path, const std::vector<std::byte>& bytes);

} // namespace slamfuse::test
