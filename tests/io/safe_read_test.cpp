// Bounded regular-file reads and message quoting: directories, FIFOs and devices are refused without
// blocking, limits are enforced before reading, hostile text is escaped and cut.
#include "io/atomic_write.h"
#include "io/message_text.h"
#include "io/safe_read.h"

#include "common/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace terranaut::io;
namespace fs = std::filesystem;

TEST(SafeRead, ReadsRegularFileWithinLimit) {
  const fs::path p = terranaut::testing::outputDir() / "safe_read_small.bin";
  std::ofstream(p, std::ios::binary) << std::string("abc\0def", 7);
  std::string s;
  ASSERT_TRUE(readRegularFile(p, 7, s).ok());
  EXPECT_EQ(s, std::string("abc\0def", 7));
  std::vector<unsigned char> v;
  ASSERT_TRUE(readRegularFile(p, 100, v).ok());
  EXPECT_EQ(v.size(), 7u);
  const ReadOutcome big = readRegularFile(p, 6, s);
  EXPECT_EQ(big.error, ReadError::TooLarge);
  EXPECT_EQ(big.problem, "is 7 bytes, larger than the limit of 6 bytes");
  EXPECT_TRUE(s.empty());
}

TEST(SafeRead, RefusesNonRegularFiles) {
  std::string s;
  ReadOutcome r = readRegularFile(terranaut::testing::outputDir(), 1 << 20, s);
  EXPECT_EQ(r.error, ReadError::NotRegular);
  EXPECT_EQ(r.problem, "is a directory, not a file");
  r = readRegularFile("/dev/zero", 1 << 20, s);
  EXPECT_EQ(r.error, ReadError::NotRegular);
  EXPECT_EQ(r.problem, "is a character device, not a regular file");
  // A FIFO with no writer: a blocking open would hang this test forever.
  const fs::path fifo = terranaut::testing::outputDir() / "safe_read.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  r = readRegularFile(fifo, 1 << 20, s);
  EXPECT_EQ(r.error, ReadError::NotRegular);
  EXPECT_EQ(r.problem, "is a FIFO, not a regular file");
  fs::remove(fifo);
  r = readRegularFile(terranaut::testing::outputDir() / "no_such_file", 1 << 20, s);
  EXPECT_EQ(r.error, ReadError::NotFound);
  EXPECT_EQ(r.problem, "file not found");
}

TEST(SafeRead, ProcFilesReportingSizeZeroAreStillBounded) {
  std::string s;
  EXPECT_TRUE(readRegularFile("/proc/self/status", 1 << 20, s).ok());
  EXPECT_FALSE(s.empty());
  EXPECT_EQ(readRegularFile("/proc/self/status", 8, s).error, ReadError::TooLarge);
}

TEST(SafeRead, ByteSizes) {
  EXPECT_EQ(byteSize(16ull << 20), "16 MiB");
  EXPECT_EQ(byteSize(1ull << 30), "1 GiB");
  EXPECT_EQ(byteSize(1536), "1536 bytes");
  EXPECT_EQ(byteSize(2048), "2 KiB");
}

TEST(MessageText, QuotedEscapesAndCuts) {
  EXPECT_EQ(quoteToken("W"), "'W'");
  EXPECT_EQ(quoteToken(std::string("a\0b\n\x1b[2J\xff", 9)), "'a\\x00b\\x0a\\x1b[2J\\xff'");
  EXPECT_EQ(quoteToken("back\\slash"), "'back\\\\slash'");
  const std::string huge(1 << 20, 'A');
  const std::string q = quoteToken(huge);
  EXPECT_EQ(q, "'" + std::string(kMaxQuotedBytes, 'A') + "'... (1048576 bytes)");
  EXPECT_EQ(printable("dir/\x01x"), "dir/\\x01x");
}

// Staged outputs: nothing reaches the target names until commit(); an abandoned batch (one output
// failed) leaves neither the outputs nor temporaries behind.
TEST(OutputBatch, AllOrNothing) {
  const fs::path d = terranaut::testing::outputDir() / "output_batch";
  fs::remove_all(d);
  fs::create_directories(d);
  std::string error;
  {
    OutputBatch batch;
    ASSERT_TRUE(writeFileAtomic(d / "a.txt", "A", &error)) << error;
    ASSERT_TRUE(writeFileAtomic(d / "b.txt", "B", &error)) << error;
    EXPECT_FALSE(fs::exists(d / "a.txt"));
    EXPECT_FALSE(writeFileAtomic(d / "missing" / "c.txt", "C", &error));
    EXPECT_EQ(error.rfind("cannot write " + (d / "missing" / "c.txt").string() +
                              ": cannot create a temporary file: No such file or directory",
                          0),
              0u)
        << error;
  }
  EXPECT_TRUE(fs::is_empty(d)) << "outputs or temporaries left behind";
  {
    OutputBatch batch;
    ASSERT_TRUE(writeFileAtomic(d / "a.txt", "A", &error));
    ASSERT_TRUE(writeFileAtomic(d / "b.txt", "B", &error));
    ASSERT_TRUE(batch.commit(&error)) << error;
  }
  EXPECT_TRUE(fs::exists(d / "a.txt"));
  EXPECT_TRUE(fs::exists(d / "b.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2);
}

TEST(OutputBatch, WriteErrorsAreReportedWithErrno) {
  // A name that cannot be created gives the path, the step and the errno text.
  std::string error;
  EXPECT_FALSE(writeFileAtomic("/proc/no_such_dir/x", "x", &error));
  EXPECT_NE(error.find("cannot write /proc/no_such_dir/x: cannot create a temporary file: "),
            std::string::npos)
      << error;
}
