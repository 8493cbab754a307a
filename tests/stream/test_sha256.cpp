// SHA-256 against the FIPS 180-2 example vectors and sha256sum.
#include "stream/sha256.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fstream>
#include <string>

using slamfuse::stream::sha256_file;
using slamfuse::stream::sha256_hex;

TEST_CASE("sha256: the FIPS 180-2 examples and the empty message") {
    const std::string abc = "abc", two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    CHECK(sha256_hex(abc.data(), abc.size()) ==
          "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex(two_blocks.data(), two_blocks.size()) ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256_hex("", 0) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    const std::string million(1000000, 'a');
    CHECK(sha256_hex(million.data(), million.size()) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256: a file read in blocks gives what sha256sum gives; a missing file is an error") {
    const std::string path = slamfuse::test::temp_dir() + "/data.bin";
    {
        std::ofstream out(path, std::ios::binary);
        for (int i = 0; i < 200000; ++i) // 200,000 bytes: several 64 KiB reads, a partial last one
            out.put(static_cast<char>((i * 131) % 251));
    }
    std::uint64_t bytes = 0;
    const std::string digest = sha256_file(path, &bytes);
    CHECK(bytes == 200000);
    const auto r = slamfuse::test::sh("sha256sum " + path + " | cut -c1-64");
    CHECK(r.out == digest + "\n");
    CHECK_THROWS_WITH_AS(sha256_file(path + ".none"), doctest::Contains("No such file"), std::runtime_error);
}
