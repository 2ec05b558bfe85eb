// SHA-256 against the FIPS 180-4 examples and against coreutils' sha256sum on a file larger than
// one read buffer.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/sha256.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

TEST(Sha256Test, FipsExamples) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, FileAgreesWithSha256sum) {
  const std::string path = (std::filesystem::temp_directory_path() / ("nasgrasp_sha_" + std::to_string(getpid()))).string();
  {
    std::ofstream file(path, std::ios::binary);
    for (int i = 0; i < 200000; ++i) file.put(static_cast<char>((i * 7919) & 0xff));
  }
  const auto out = testing::RunShell("sha256sum " + path);
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_EQ(Sha256OfFile(path), out.text.substr(0, 64));
  std::filesystem::remove(path);
  EXPECT_THROW(Sha256OfFile(path), std::runtime_error);
}

}  // namespace
}  // namespace nasgrasp
