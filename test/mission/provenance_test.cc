// Copyright 2026 trench_finder developers. Apache-2.0.
//
// mission/provenance.h: SHA-256 against the FIPS 180-4 examples and sha256sum, the build
// version's form, unreadable inputs.
#include "trench_finder/mission/provenance.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_provenance_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));

TEST(Sha256, GivenTheFips180ExamplesWhenHashedThenTheirPublishedDigests) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // 55, 56 and 64 bytes: the padding's boundary cases give distinct digests of 64 digits.
  EXPECT_NE(sha256Hex(std::string(55, 'x')), sha256Hex(std::string(56, 'x')));
  EXPECT_EQ(sha256Hex(std::string(64, 'x')).size(), 64U);
}

TEST(Sha256, GivenAFileWhenDescribedThenAbsolutePathAndTheDigestSha256sumPrints) {
  const std::string path = kScratchRoot + "/input.yaml";
  std::filesystem::create_directories(kScratchRoot);
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 100000; ++i) out << "line " << i << '\n';
  }
  const InputFile f = describeInput("mission", path);
  EXPECT_EQ(f.role, "mission");
  EXPECT_TRUE(std::filesystem::path(f.path).is_absolute());
  EXPECT_TRUE(f.error.empty());
  std::string expected;
  if (std::FILE* p = popen(("sha256sum '" + path + "'").c_str(), "r")) {
    char buf[65] = {};
    if (std::fread(buf, 1, 64, p) == 64) expected = buf;
    pclose(p);
  }
  ASSERT_EQ(expected.size(), 64U) << "sha256sum did not run";
  EXPECT_EQ(f.sha256, expected);
}

TEST(Sha256, GivenAMissingFileOrAFolderWhenDescribedThenAnErrorAndNoDigest) {
  const InputFile missing = describeInput("world grid", kScratchRoot + "/absent.yaml");
  EXPECT_TRUE(missing.sha256.empty());
  EXPECT_FALSE(missing.error.empty());
  std::filesystem::create_directories(kScratchRoot + "/folder");
  const InputFile folder = describeInput("world grid", kScratchRoot + "/folder");
  EXPECT_TRUE(folder.sha256.empty());
  EXPECT_EQ(folder.error, "not a regular file");
}

TEST(BuildVersion, GivenThisBuildWhenAskedThenTheProjectVersionAndTheCommitWhenInGit) {
  const std::string v = buildVersion();
  EXPECT_TRUE(std::regex_match(v, std::regex(R"(\d+\.\d+\.\d+(\+g[0-9a-f]{12}(-dirty)?)?)"))) << v;
  if (std::filesystem::exists(std::string(TRENCH_FINDER_SOURCE_DIR) + "/.git")) {
    EXPECT_NE(v.find("+g"), std::string::npos) << v;
  }
}

}  // namespace
}  // namespace trench_finder::mission
