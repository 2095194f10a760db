// Every kind of bad input gets an IoError naming the file, the position and the reason, and no
// writer leaves a half-written file behind.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/common/Error.h"
#include "core/common/MemoryAvailable.h"
#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core::io {
namespace {

namespace fs = std::filesystem;

class BadInput : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = m_dir + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  /// Reads path expecting an IoError; returns its message (which must name the file).
  std::string errorOf(const std::string& path, const ReadOptions& options = {}) {
    try {
      readCloud(path, options);
    } catch (const IoError& error) {
      EXPECT_EQ(error.file(), path);
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
      return error.what();
    }
    ADD_FAILURE() << "no error reading " << path;
    return {};
  }
  std::string validFile(const std::string& extension, std::size_t points = 100) {
    PointCloud cloud = test::uniformBall(points, 1.0, 31);
    cloud.addField("intensity", ScalarType::Float32);
    const std::string path = m_dir + "/valid" + extension;
    writeCloud(path, cloud);
    return path;
  }
  std::string m_dir = test::makeTempDir();
};

const std::string kPcdHeader =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";

#define EXPECT_CONTAINS(text, part)               \
  EXPECT_NE((text).find(part), std::string::npos) \
      << "message: " << (text) << "\nexpected: " << (part)

TEST_F(BadInput, TruncatedBinaryFilesNameTheRecord) {
  for (const char* extension : {".pcd", ".ply", ".las"}) {
    const std::string path = validFile(extension);
    const std::string bytes = readBytes(path);
    const std::string cut =
        write(std::string("cut") + extension, bytes.substr(0, bytes.size() - 7));
    const std::string message = errorOf(cut);
    EXPECT_CONTAINS(message, "truncated");
    EXPECT_TRUE(message.find("record 99") != std::string::npos ||
                message.find("vertex 99") != std::string::npos)
        << message;
  }
  const std::string kitti = write("frame.bin", std::string(16 * 3 + 5, '\0'));
  const std::string message = errorOf(kitti);
  EXPECT_CONTAINS(message, "record 3 (byte 48)");
  EXPECT_CONTAINS(message, "not a multiple of the 16-byte");
  EXPECT_CONTAINS(errorOf(write("sweep.pcd.bin", std::string(20 * 2 + 3, '\0'))),
                  "20-byte nuScenes");
}

TEST_F(BadInput, TextCutMidLine) {
  const std::string message = errorOf(write("cut.xyz", "1 2 3\n4 5 6\n7 8"));
  EXPECT_CONTAINS(message, "line 3: 2 values, expected 3");
}

TEST_F(BadInput, HeaderThatLiesAboutTheCount) {
  EXPECT_CONTAINS(errorOf(write("few.pcd", kPcdHeader + "1 2 3\n4 5 6\n")),
                  "truncated: header declares 3 points, found 2");
  EXPECT_CONTAINS(errorOf(write("many.pcd", kPcdHeader + "1 2 3\n4 5 6\n7 8 9\n1 1 1\n")),
                  "line 14: more data lines than the header's POINTS 3");
  std::string disagree = kPcdHeader;
  disagree.replace(disagree.find("POINTS 3"), 8, "POINTS 4");
  EXPECT_CONTAINS(errorOf(write("disagree.pcd", disagree + "1 2 3\n")),
                  "POINTS 4 disagrees with WIDTH x HEIGHT = 3");
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n1 2 3\n";
  EXPECT_CONTAINS(errorOf(write("few.ply", ply)), "truncated: file ends inside the vertex element");
}

TEST_F(BadInput, UnknownOrMissingFields) {
  std::string unknownType = kPcdHeader;
  unknownType.replace(unknownType.find("TYPE F F F"), 10, "TYPE F F Q");
  EXPECT_CONTAINS(errorOf(write("type.pcd", unknownType + "1 2 3\n")),
                  "line 4: TYPE 'Q' is not F, I or U");
  std::string noZ = "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n";
  EXPECT_CONTAINS(errorOf(write("noz.pcd", noZ)), "line 6: missing field 'z'");
  EXPECT_CONTAINS(errorOf(write("keyword.pcd", "VERSION 0.7\nFIELDZ x y z\n")),
                  "line 2: unknown PCD header keyword 'FIELDZ'");
  ReadOptions columns;
  columns.columns = {"a", "y", "z"};
  EXPECT_CONTAINS(errorOf(write("cols.xyz", "1 2 3\n"), columns), "no 'x' column");
  EXPECT_CONTAINS(
      errorOf(write("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n")),
      "no vertex element");
}

TEST_F(BadInput, PlyRgbPropertyBesideRedGreenBlueIsRefused) {  // found by fuzz_readers
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar rgb\nproperty uchar green\nend_header\n1 2 3 4 5\n";
  EXPECT_CONTAINS(errorOf(write("rgb.ply", ply)), "both an 'rgb' property and red/green/blue");
}

TEST_F(BadInput, SeparatorOnlyLinesAreBlank) {  // found by fuzz_readers
  const ReadResult result = readCloud(write("commas.csv", " ,;\n1,2,3\n,,\n4;5;6\n"));
  EXPECT_EQ(result.cloud.size(), 2U);
}

TEST_F(BadInput, NonNumericText) {
  EXPECT_CONTAINS(errorOf(write("word.xyz", "1 2 3\n4 5 abc\n")),
                  "line 2, column 3: 'abc' is not a number");
  EXPECT_CONTAINS(errorOf(write("word.pcd", kPcdHeader + "1 2 3\n4 x 6\n7 8 9\n")),
                  "line 12, column 2: 'x' is not a number");
}

TEST_F(BadInput, NonFiniteCoordinatesAreDroppedAndCountedOrRejected) {
  const std::string path = write("nan.xyz", "1 2 3\nnan 5 6\n7 inf 9\n10 11 12\n");
  const ReadResult result = readCloud(path);
  EXPECT_EQ(result.cloud.size(), 2U);
  EXPECT_EQ(result.report.droppedNonFinite, 2U);
  EXPECT_EQ(result.report.recordsInFile, 4U);
  ASSERT_EQ(result.report.warnings.size(), 1U);
  EXPECT_CONTAINS(result.report.warnings[0], "dropped 2 points");
  ReadOptions reject;
  reject.nonFinite = NonFinitePolicy::Reject;
  EXPECT_CONTAINS(errorOf(path, reject), "point 1: non-finite coordinate");
  EXPECT_CONTAINS(errorOf(write("allnan.xyz", "nan 1 1\n")), "all 1 points have NaN");
}

TEST_F(BadInput, EmptyFilesAndFilesWithoutPoints) {
  for (const char* name : {"e.pcd", "e.ply", "e.las", "e.xyz", "e.bin", "e.pcd.bin"}) {
    EXPECT_CONTAINS(errorOf(write(name, "")), "empty file");
  }
  EXPECT_CONTAINS(errorOf(write("comments.xyz", "# nothing\n\n")), "holds no points");
}

TEST_F(BadInput, DirectoryAndMissingFile) {
  const std::string dir = m_dir + "/folder.pcd";
  fs::create_directories(dir);
  EXPECT_CONTAINS(errorOf(dir), "is a directory");
  EXPECT_CONTAINS(errorOf(m_dir + "/absent.ply"), "cannot open: No such file");
  EXPECT_CONTAINS(errorOf(write("cloud.foo", "1 2 3\n")), "unknown point cloud format");
  EXPECT_CONTAINS(errorOf(write("cloud.laz", "LASF")), "shorter than a LAS header");
}

TEST_F(BadInput, BinaryFileThatIsNotACloud) {
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\rIHDR\0\0\0\x10", 12);
  for (int i = 0; i < 200; ++i) {
    png.push_back(static_cast<char>(i * 37));
  }
  EXPECT_CONTAINS(errorOf(write("image.pcd", png)), "binary data where a PCD header line");
  EXPECT_CONTAINS(errorOf(write("image.xyz", png)), "NUL byte");
  EXPECT_CONTAINS(errorOf(write("image.las", png)), "no LASF signature");
  EXPECT_CONTAINS(errorOf(write("image.ply", png)), "does not start with 'ply'");
  std::string noise(16 * 64, '\0');
  for (std::size_t i = 0; i < noise.size(); ++i) {
    noise[i] = static_cast<char>(0x7F + (i % 3));  // exponent bytes of huge or NaN floats
  }
  EXPECT_CONTAINS(errorOf(write("noise.bin", noise)), "not a KITTI");
}

TEST_F(BadInput, TenGigabyteHeaderClaimFailsBeforeAllocating) {
  const std::string header =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 900000000\nHEIGHT 1\nPOINTS 900000000\n";
  const std::string binary =
      errorOf(write("huge.pcd", header + "DATA binary\n" + std::string(24, '\0')));
  EXPECT_CONTAINS(binary, "declares 900000000 points");
  EXPECT_CONTAINS(binary, "10.1 GB");
  // 2^63 points: the size in a unit that reads (it printed as 17179869184.0 GB).
  const std::string exa =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 9223372036854775808\nHEIGHT 1\n"
      "POINTS 9223372036854775808\n";
  EXPECT_CONTAINS(errorOf(write("exa.pcd", exa + "DATA binary\n" + std::string(24, '\0'))),
                  "16384.0 PB");
  EXPECT_CONTAINS(errorOf(write("huge_ascii.pcd", header + "DATA ascii\n1 2 3\n")), "truncated");
  EXPECT_CONTAINS(errorOf(write("huge.ply",
                                "ply\nformat binary_little_endian 1.0\nelement vertex "
                                "900000000\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n" +
                                    std::string(12, '\0'))),
                  "truncated");
  std::string las = readBytes(validFile(".las", 10));
  const std::uint64_t claim = 900000000ULL;
  std::memcpy(las.data() + 247, &claim, 8);  // LAS 1.4 64-bit point count
  EXPECT_CONTAINS(errorOf(write("huge.las", las)), "declares 900000000 points");
}

TEST_F(BadInput, ACloudBiggerThanTheMemoryLeftFailsBeforeItIsRead) {
  // A complete LAS of five billion points, sparse on disk: its records are all there (no
  // truncation), but they need more memory than this machine has.
  std::string las = readBytes(validFile(".las", 10));
  const std::uint64_t claim = 5000000000ULL;
  const std::optional<std::uint64_t> available = memoryAvailableBytes();
  if (!available || *available / 16 > claim) {
    GTEST_SKIP() << "this machine has memory for five billion points";
  }
  std::memcpy(las.data() + 247, &claim, 8);  // LAS 1.4 64-bit point count
  const std::uint32_t legacy = 0;            // above 2^32 - 1: the 32-bit count is 0
  std::memcpy(las.data() + 107, &legacy, 4);
  std::uint32_t pointOffset;
  std::uint16_t recordLength;
  std::memcpy(&pointOffset, las.data() + 96, 4);
  std::memcpy(&recordLength, las.data() + 105, 2);
  const std::string path = write("five_billion.las", las.substr(0, pointOffset));
  std::filesystem::resize_file(path, pointOffset + claim * recordLength);
  const std::string error = errorOf(path);
  EXPECT_CONTAINS(error, "5000000000 points");
  EXPECT_CONTAINS(error, "this process can take");
  std::filesystem::remove(path);
}

TEST_F(BadInput, FailedWriteLeavesNoFile) {
  const PointCloud cloud = test::uniformBall(1000, 1.0, 32);
  EXPECT_THROW(writeCloud(m_dir + "/missing/dir/out.pcd", cloud), IoError);
  EXPECT_FALSE(fs::exists(m_dir + "/missing"));
  EXPECT_THROW(writeCloud(m_dir + "/out.bin", cloud), IoError);  // no KITTI writer

  CancelToken token;
  token.requestCancel();
  TaskContext cancelled({}, &token);
  for (const char* name : {"out.pcd", "out.ply", "out.las", "out.xyz"}) {
    EXPECT_THROW(writeCloud(m_dir + "/" + name, cloud, cancelled), CancelledError);
  }
  // Nothing at all appeared: neither outputs nor temporaries.
  for (const auto& entry : fs::directory_iterator(m_dir)) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
  // A valid earlier file survives a failed overwrite untouched.
  const std::string keep = m_dir + "/keep.pcd";
  writeCloud(keep, cloud);
  const std::string before = readBytes(keep);
  EXPECT_THROW(writeCloud(keep, test::uniformBall(5, 1.0, 33), cancelled), CancelledError);
  EXPECT_EQ(readBytes(keep), before);
}

TEST_F(BadInput, CancellationReachesEveryReader) {
  // Ctrl-C in the CLI and Cancel in the window set the task's token: every reader stops on it.
  const PointCloud cloud = test::uniformBall(70000, 1.0, 34);
  CancelToken token;
  token.requestCancel();
  TaskContext cancelled({}, &token);
  for (const char* name : {"c.pcd", "c.ply", "c.las", "c.laz", "c.xyz"}) {
    writeCloud(m_dir + "/" + name, cloud);
    EXPECT_THROW(readCloud(m_dir + "/" + name, {}, cancelled), CancelledError) << name;
  }
  std::string kitti(70000 * 16, '\0');
  EXPECT_THROW(readCloud(write("c.bin", kitti), {}, cancelled), CancelledError) << "KITTI";
}

TEST_F(BadInput, CorruptLasHeaders) {
  std::string las = readBytes(validFile(".las", 10));
  std::string format = las;
  format[104] = 5;
  EXPECT_CONTAINS(errorOf(write("format.las", format)), "point data format 5 carries waveforms");
  format[104] = 11;
  EXPECT_CONTAINS(errorOf(write("format.las", format)), "point data format 11 is not supported");
  std::string compressed = las;
  compressed[104] = static_cast<char>(0x80 | las[104]);
  EXPECT_CONTAINS(errorOf(write("laz.las", compressed)), "says LAZ but the file has no LASzip VLR");
  compressed[104] = static_cast<char>(0x40 | las[104]);
  EXPECT_CONTAINS(errorOf(write("laz.las", compressed)), "obsolete compression");
  std::string scale = las;
  std::memset(scale.data() + 131, 0, 8);
  EXPECT_CONTAINS(errorOf(write("scale.las", scale)), "invalid x scale");
  const double huge = 1e300;
  std::memcpy(scale.data() + 131, &huge, 8);
  EXPECT_CONTAINS(errorOf(write("scale.las", scale)), "coordinates out of range");
}

TEST_F(BadInput, ACompressedPcdClaimingMoreThanLzfCanHoldFailsBeforeAllocating) {
  const std::string milk = test::sharedFile("pcl_tutorials/milk.pcd");
  LIDARSCOPE_REQUIRE_SHARED(milk);
  std::string bytes = readBytes(milk);
  // The campaign's reproducer: WIDTH and POINTS 268435455, the LZF block's claim 16 bytes each.
  const auto replaceLine = [&](const std::string& key, const std::string& value) {
    const std::size_t at = bytes.find("\n" + key + " ");
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t end = bytes.find('\n', at + 1);
    bytes.replace(at + 1, end - at - 1, key + " " + value);
  };
  replaceLine("WIDTH", "268435455");
  replaceLine("HEIGHT", "1");
  replaceLine("POINTS", "268435455");
  const std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  const std::uint32_t claim = 268435455U * 16U;
  std::memcpy(bytes.data() + data + 4, &claim, 4);
  struct rusage before {};
  getrusage(RUSAGE_SELF, &before);
  EXPECT_CONTAINS(errorOf(write("huge.pcd", bytes)), "more than LZF's 88-fold expansion allows");
  struct rusage after {};
  getrusage(RUSAGE_SELF, &after);
  // Peak memory (kB) grew by less than 100 MB: the 4.2 GB claim was never allocated.
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024);
}

TEST_F(BadInput, FilesWithTensOfThousandsOfFieldsAreRefusedByTheLimit) {
  std::string longLine;
  for (int i = 0; i < 200000; ++i) {
    longLine += "1 ";
  }
  EXPECT_CONTAINS(errorOf(write("long.xyz", longLine + "\n")),
                  "200000 columns exceed the limit of 1024 fields per point");
  std::string pcd = "VERSION 0.7\nFIELDS";
  for (int i = 0; i < 40000; ++i) {
    pcd += " f" + std::to_string(i);
  }
  EXPECT_CONTAINS(errorOf(write("wide.pcd", pcd + "\nSIZE 4\n")), "40000 FIELDS exceed the limit");
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 1\n";
  for (int i = 0; i < 2000; ++i) {
    ply += "property float p" + std::to_string(i) + "\n";
  }
  EXPECT_CONTAINS(errorOf(write("wide.ply", ply + "end_header\n")),
                  "1025 properties exceed the limit");
}

TEST_F(BadInput, PcdWidthTimesHeightThatWrapsOrIsZeroIsRefused) {
  const std::string tail = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  EXPECT_CONTAINS(
      errorOf(write("wrap.pcd", "VERSION 0.7\n" + tail +
                                    "WIDTH 9223372036854775809\nHEIGHT 2\nPOINTS 2\nDATA ascii\n"
                                    "1 2 3\n4 5 6\n")),
      "does not fit 64 bits");
  EXPECT_CONTAINS(
      errorOf(write("zero.pcd",
                    "VERSION 0.7\n" + tail + "WIDTH 0\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n")),
      "disagrees with WIDTH x HEIGHT = 0");
}

TEST_F(BadInput, PlyAsciiValueOutsideItsIntegerTypeIsRefused) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar "
      "blue\nend_header\n";
  EXPECT_CONTAINS(errorOf(write("red.ply", ply + "1 2 3 300 0 0\n")),
                  "300 does not fit the u8 property 'red'");
  EXPECT_CONTAINS(errorOf(write("half.ply", ply + "1 2 3 1.5 0 0\n")), "does not fit");
}

TEST_F(BadInput, TextNumbersAsStrtodReadsThemAndAByteOrderMark) {
  const std::string path =
      write("plus.xyz", "\xEF\xBB\xBFx y z intensity\n+5 1e-400 -0.5 1e400\n2 3 4 5\n");
  const ReadResult read = readCloud(path);
  ASSERT_EQ(read.cloud.size(), 2U);
  EXPECT_EQ(read.cloud.worldPoint(0), Eigen::Vector3d(5, 0, -0.5));
  EXPECT_TRUE(std::isinf(read.cloud.field("intensity").data<float>()[0]));
  EXPECT_CONTAINS(errorOf(write("plusminus.xyz", "1 2 3\n+-5 1 2\n")), "line 2, column 1");
  // Carriage returns alone end lines too (they read as one point of 600 columns before).
  std::string mac;
  for (int i = 0; i < 200; ++i) {
    mac += std::to_string(i) + " 1 2\r";
  }
  const ReadResult classic = readCloud(write("mac.xyz", mac));
  EXPECT_EQ(classic.cloud.size(), 200U);
  EXPECT_EQ(classic.cloud.fields().size(), 0U);
  EXPECT_EQ(readCloud(write("dos.xyz", "1 2 3\r\n4 5 6\r\n")).cloud.size(), 2U);
}

TEST_F(BadInput, PointsFarFromTheOriginAreReadWithAWarningOfTheirPrecision) {
  // 100 km from the first point a float position is held to +-3.9 mm: said, not silent.
  const ReadResult far = readCloud(write("far.xyz", "0 0 0\n100000.0012 0 0\n"));
  ASSERT_EQ(far.report.warnings.size(), 1U);
  EXPECT_CONTAINS(far.report.warnings[0], "points reach 100000 m from the cloud's origin");
  EXPECT_CONTAINS(far.report.warnings[0], "+-3.9 mm");
  EXPECT_TRUE(readCloud(write("near.xyz", "0 0 0\n1000.0012 0 0\n")).report.warnings.empty());
}

TEST_F(BadInput, PlyErrorPositionsLieInsideTheFile) {
  // A face list claiming 2^32 - 1 indices before the vertices: the error is at the list's record.
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar uint "
      "vertex_indices\n"
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  std::string faces = header;
  faces += std::string("\xff", 1) + std::string(12, '\0');  // uchar count 255, 3 indices present
  const std::string listError = errorOf(write("faces.ply", faces));
  EXPECT_CONTAINS(listError, "byte " + std::to_string(header.size()));
  EXPECT_CONTAINS(listError, "lists 255 items");
  // A header whose end_header has no newline, then nothing: the position is the file's end.
  const std::string cut =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header";
  const std::string cutError = errorOf(write("cut.ply", cut));
  EXPECT_EQ(cutError.find("byte " + std::to_string(cut.size() + 1)), std::string::npos) << cutError;
  EXPECT_CONTAINS(cutError, std::to_string(cut.size()));
}

TEST_F(BadInput, AFirstLineOfNamesIsReportedAsTakenForColumnNames) {
  const ReadResult read = readCloud(write("names.txt", "# survey\nX Y Z amplitude\n1 2 3 4\n"));
  ASSERT_EQ(read.report.notes.size(), 1U);
  EXPECT_CONTAINS(read.report.notes[0], "line 2 taken as column names (x y z amplitude)");
  EXPECT_TRUE(readCloud(write("plain.xyz", "1 2 3\n")).report.notes.empty());
  // A first line that is a title, not names: the error says what it was taken for.
  EXPECT_CONTAINS(errorOf(write("title.txt", "station 4 7\n1 2 3\n")),
                  "no 'x' column (line 1 was taken as column names: station 4 7;");
}

TEST_F(BadInput, CorruptCompressedPcd) {
  const std::string header =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA binary_compressed\n";
  std::string sizes(8, '\0');
  const std::uint32_t compressed = 4;
  const std::uint32_t raw = 24;
  std::memcpy(sizes.data(), &compressed, 4);
  std::memcpy(sizes.data() + 4, &raw, 4);
  EXPECT_CONTAINS(errorOf(write("lzf.pcd", header + sizes + std::string("\x1f\x00\x00\x00", 4))),
                  "corrupt binary_compressed");
  EXPECT_CONTAINS(errorOf(write("lzf2.pcd", header + sizes)), "truncated: compressed block");
}

}  // namespace
}  // namespace lidarscope::core::io
