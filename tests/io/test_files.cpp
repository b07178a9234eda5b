// Files and manifests: SHA-256 against the standard's test vectors, HDF5 round trip,
// a truncated or missing HDF5 file refused, an edited output refused by its manifest,
// atomic writes, a run's segments joined in time order.
#include <gtest/gtest.h>

#include "scratch_dir.hpp"

#include <filesystem>
#include <unistd.h>

#include <fstream>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/run_file.hpp"
#include "io/sha256.hpp"

namespace {

std::string hashOf(const std::string& text) {
  io::Sha256 h;
  h.update(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  return h.hexDigest();
}

std::string temp(const std::string& name) { return scratch() + "/" + name; }

}  // namespace

TEST(Sha256, MatchesTheStandardTestVectors) {
  // FIPS 180-2 examples
  EXPECT_EQ(hashOf(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hashOf("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hashOf("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(hashOf(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(H5File, RoundTripsArraysScalarsAndStrings) {
  const std::string path = temp("roundtrip.h5");
  {
    io::H5Writer w(path);
    std::vector<double> big(20000);
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = 0.5 * static_cast<double>(i);
    w.writeDoubles("a/b/big", big, {100, 200});
    w.writeInts("ints", {1, -2, 3}, {3});
    w.writeScalar("s", 2.5);
    w.writeString("config", "{\"x\": 1}");
  }
  io::H5Reader r(path);
  io::Shape shape;
  const std::vector<double> big = r.readDoubles("a/b/big", &shape);
  EXPECT_EQ(shape, (io::Shape{100, 200}));
  EXPECT_EQ(big[12345], 0.5 * 12345);
  EXPECT_EQ(r.readInts("ints")[1], -2);
  EXPECT_EQ(r.readScalar("s"), 2.5);
  EXPECT_EQ(r.readString("config"), "{\"x\": 1}");
  EXPECT_FALSE(r.has("a/missing"));
  EXPECT_FALSE(r.has("nope/deeper"));
  EXPECT_THROW(r.readDoubles("a/missing"), std::runtime_error);
}

TEST(RunFile, SegmentsJoinInTimeOrderDroppingRepeatedRecords) {
  // a run to t = 2 and its continuation, which repeats t = 2 and goes on to 4
  auto segment = [](const std::string& path, std::vector<double> t) {
    io::H5Writer w(path);
    std::vector<double> y(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) y[k] = 10.0 * t[k];
    for (const char* name : {"flow/time", "flow/discharged_mass", "flow/kinetic_energy", "flow/free_surface",
                             "flow/contacts", "flow/mean_speed"})
      w.writeDoubles(name, std::string(name) == "flow/time" ? t : y, {t.size()});
  };
  segment(temp("first.h5"), {0.0, 1.0, 2.0});
  segment(temp("second.h5"), {2.0, 3.0, 4.0});
  const cg::TimeSeries s = io::readJoinedTimeSeries({temp("first.h5"), temp("second.h5")});
  EXPECT_EQ(s.time, (std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0}));
  EXPECT_EQ(s.mean_speed, (std::vector<double>{0.0, 10.0, 20.0, 30.0, 40.0}));
  EXPECT_EQ(s.free_surface.size(), 5u);
  // given out of order, the earlier segment adds nothing
  EXPECT_EQ(io::readJoinedTimeSeries({temp("second.h5"), temp("first.h5")}).time.size(), 3u);
}

TEST(H5File, TruncatedOrMissingFilesAreRefusedWithTheirName) {
  const std::string path = temp("truncated.h5");
  {
    io::H5Writer w(path);
    w.writeDoubles("x", std::vector<double>(50000, 1.0), {50000});
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  try {
    io::H5Reader r(path);
    r.readDoubles("x");
    ADD_FAILURE() << "a truncated file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(io::H5Reader(temp("missing.h5")), std::runtime_error);
}

TEST(Manifest, AnEditedOutputIsRefused) {
  const std::string out = temp("output.txt"), manifest = temp("output.manifest.json");
  io::writeTextAtomically(out, "result 1\n");
  io::Manifest m;
  m.stage = "test";
  m.config = {{"k", 1}};
  m.outputs = {io::recordFile(out)};
  io::writeManifest(manifest, m);
  EXPECT_EQ(io::readVerifiedManifest(manifest).outputs[0].sha256, m.outputs[0].sha256);
  std::ofstream(out, std::ios::app) << "edited\n";
  try {
    io::readVerifiedManifest(manifest);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("edited or truncated"), std::string::npos);
  }
  std::filesystem::remove(out);
  EXPECT_THROW(io::readVerifiedManifest(manifest), std::runtime_error);
}

TEST(Manifest, AnOutputRecordedRelativeToAnotherDirectoryIsFoundBesideIt) {
  // as a stage run elsewhere records it: a relative path that does not resolve from here
  const std::filesystem::path dir = temp("moved");
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "run.txt").string(), manifest = (dir / "run.manifest.json").string();
  io::writeTextAtomically(out, "result 1\n");
  io::Manifest m;
  m.stage = "test";
  m.config = {{"k", 1}};
  m.outputs = {io::recordFile(out)};
  m.outputs[0].path = "elsewhere/run.txt";
  io::writeManifest(manifest, m);
  const io::Manifest read = io::readVerifiedManifest(manifest);
  EXPECT_EQ(read.outputs[0].path, out);
  // the file beside it must still be the one recorded
  io::writeTextAtomically(out, "result 2\n");
  EXPECT_THROW(io::readVerifiedManifest(manifest), std::runtime_error);
  std::filesystem::remove(out);
  try {
    io::readVerifiedManifest(manifest);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("elsewhere/run.txt is missing"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, AWriteIntoAReadOnlyFolderFailsAndLeavesNothing) {
  const std::filesystem::path dir = temp("readonly");
  std::filesystem::create_directories(dir);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const std::string target = (dir / "out.txt").string();
  const bool root = ::geteuid() == 0;  // root ignores permission bits
  if (!root) {
    EXPECT_THROW(io::writeTextAtomically(target, "x"), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(target));
    EXPECT_FALSE(std::filesystem::exists(target + ".tmp"));
  }
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  // a missing folder fails the same way, for root too
  EXPECT_THROW(io::writeTextAtomically(temp("no/such/dir/out.txt"), "x"), std::runtime_error);
  EXPECT_THROW(io::H5Writer(temp("no/such/dir/out.h5")), std::runtime_error);
}
