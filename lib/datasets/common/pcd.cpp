#include "datasets/common/pcd.hpp"

#include "bag/points.hpp"
#include "bag/stream.hpp"
#include "datasets/common/text.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace slamfuse::datasets {

namespace {

/// PCD TYPE (F, U, I) and SIZE to a PointField datatype code.
std::uint8_t datatype(char type, int size) {
    if (type == 'F' && size == 4) return 7;
    if (type == 'F' && size == 8) return 8;
    const int log = size == 1 ? 0 : size == 2 ? 1 : size == 4 ? 2 : -1;
    if ((type != 'U' && type != 'I') || log < 0) return 0;
    return std::uint8_t(1 + 2 * log + (type == 'U' ? 1 : 0));
}

} // namespace

std::vector<stream::Point> read_pcd(const std::string& path, std::int64_t stamp_ns) {
    require_file(path, "PCD scan");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> names;
    std::vector<int> sizes, counts;
    std::string types, data;
    std::uint32_t width = 0, height = 1;
    for (std::string line; data.empty() && std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "FIELDS")
            for (std::string n; ls >> n;)
                names.push_back(n);
        else if (key == "SIZE")
            for (int v; ls >> v;)
                sizes.push_back(v);
        else if (key == "TYPE")
            for (char t; ls >> t;)
                types.push_back(t);
        else if (key == "COUNT")
            for (int v; ls >> v;)
                counts.push_back(v);
        else if (key == "WIDTH")
            ls >> width;
        else if (key == "HEIGHT")
            ls >> height;
        else if (key == "DATA")
            ls >> data;
    }
    if (data.empty() || names.empty()) throw DatasetError(path + ": not a PCD file (no FIELDS or DATA line)");
    if (counts.empty()) counts.assign(names.size(), 1);
    if (sizes.size() != names.size() || types.size() != names.size() || counts.size() != names.size())
        throw DatasetError(path + ": PCD FIELDS, SIZE, TYPE and COUNT differ in length");
    if (data != "ascii" && data != "binary")
        throw DatasetError(path + ": PCD DATA " + data + " is not supported (ascii, binary)");
    std::vector<bag::PointFieldDesc> fields;
    std::uint32_t step = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::uint8_t code = datatype(types[i], sizes[i]);
        if (code == 0) throw DatasetError(path + ": PCD field " + names[i] + " has an unknown TYPE/SIZE");
        fields.push_back({names[i], step, code});
        step += std::uint32_t(sizes[i] * counts[i]);
    }
    const std::size_t n = std::size_t(width) * height;
    std::vector<std::uint8_t> bytes(n * step);
    if (data == "binary") {
        in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
        if (std::size_t(in.gcount()) != bytes.size())
            throw DatasetError(path + ": PCD data is shorter than its " + std::to_string(n) + " points");
    } else {
        // ASCII: each value stored in its declared type, so the same decoder reads both.
        for (std::size_t p = 0; p < n; ++p)
            for (std::size_t i = 0; i < names.size(); ++i)
                for (int c = 0; c < counts[i]; ++c) {
                    std::string token;
                    char* end = nullptr;
                    const double v = (in >> token) ? std::strtod(token.c_str(), &end) : 0; // also "nan"
                    if (token.empty() || *end != '\0')
                        throw DatasetError(path + ": PCD point " + std::to_string(p + 1) +
                                           " has a missing or bad value");
                    std::uint8_t* at = bytes.data() + p * step + fields[i].offset + std::size_t(c * sizes[i]);
                    const auto put = [&](auto x) { std::memcpy(at, &x, sizeof x); };
                    switch (fields[i].datatype) {
                    case 1:
                        put(std::int8_t(v));
                        break;
                    case 2:
                        put(std::uint8_t(v));
                        break;
                    case 3:
                        put(std::int16_t(v));
                        break;
                    case 4:
                        put(std::uint16_t(v));
                        break;
                    case 5:
                        put(std::int32_t(v));
                        break;
                    case 6:
                        put(std::uint32_t(v));
                        break;
                    case 7:
                        put(float(v));
                        break;
                    default:
                        put(v);
                        break;
                    }
                }
    }
    try {
        return bag::to_stream(bag::decode_points(bytes.data(), bytes.size(), 1, std::uint32_t(n), n * step,
                                                 step, fields, stamp_ns));
    } catch (const std::invalid_argument& e) {
        throw DatasetError(path + ": " + e.what());
    }
}

} // namespace slamfuse::datasets
