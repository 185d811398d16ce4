// The plumbing of sim/base: the atomic file writer, CSV, number printing, shell quoting and the
// worker pool.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/atomic_file.hpp"
#include "sim/base/csv.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/folder_lock.hpp"
#include "sim/base/folder_name.hpp"
#include "sim/base/json.hpp"
#include "sim/base/message_text.hpp"
#include "sim/base/number_text.hpp"
#include "sim/base/shell_quote.hpp"
#include "sim/base/worker_pool.hpp"
#include "tests/file_size_limit.hpp"

namespace swarmbox {
namespace {

// WorkerPool: blocks cover [0, n) exactly once, contiguous, as many as threads allow and
// min_block permits, the same for every call; exceptions reach the caller; the pool is reused.
TEST(WorkerPool, BlocksCoverTheRangeOnceAndDependOnlyOnTheirArguments) {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    for (std::size_t n : {0u, 1u, 7u, 100u, 1001u}) {
      for (std::size_t min_block : {1u, 10u, 400u}) {
        std::vector<int> hits(n, 0);
        std::vector<std::size_t> owner(n, 99);
        pool.for_blocks(n, min_block, [&](std::size_t block, std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) {
            ++hits[i];
            owner[i] = block;
          }
        });
        const std::size_t blocks = pool.blocks(n, min_block);
        EXPECT_EQ(pool.max_blocks(), threads == 1 ? 1u : 4u * static_cast<std::size_t>(threads));
        EXPECT_LE(blocks, pool.max_blocks());
        EXPECT_GE(blocks, 1u);
        const std::size_t most = n / min_block, t = static_cast<std::size_t>(threads);
        EXPECT_EQ(blocks, most < t ? std::max<std::size_t>(1, most)
                                   : (t == 1 ? 1 : t * std::min<std::size_t>(4, most / t)))
            << "threads " << threads << " n " << n << " min_block " << min_block;
        EXPECT_TRUE(blocks < t || blocks % t == 0) << "a whole number of blocks per thread";
        for (std::size_t i = 0; i < n; ++i) {
          EXPECT_EQ(hits[i], 1) << "threads " << threads << " n " << n << " i " << i;
          EXPECT_LT(owner[i], blocks);
          if (i > 0) {
            EXPECT_LE(owner[i - 1], owner[i]);  // contiguous, in block order
          }
        }
      }
    }
  }
}

TEST(WorkerPool, RethrowsABlocksExceptionAndStaysUsable) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.for_blocks(1000, 1,
                               [](std::size_t block, std::size_t, std::size_t) {
                                 if (block == 1) throw std::runtime_error("block 1 failed");
                               }),
               std::runtime_error);
  std::vector<int> hits(1000, 0);
  for (int round = 0; round < 50; ++round)
    pool.for_blocks(hits.size(), 1, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) ++hits[i];
    });
  EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 50; }));
}

// beside(): a job on a worker while the caller goes on. Here it runs until the caller has
// finished three for_blocks over both threads' blocks: those must not wait for the busy worker
// (the caller takes the blocks it has not), or this test hangs. Every block still runs once.
TEST(WorkerPool, ForBlocksDoesNotWaitForAWorkerBusyBeside) {
  WorkerPool pool(2);
  std::atomic<bool> release{false}, started{false};
  int job_runs = 0;
  auto job = [&] {
    started = true;
    while (!release) std::this_thread::yield();
    ++job_runs;
  };
  pool.beside(job);
  while (!started) std::this_thread::yield();  // the worker is in the job
  EXPECT_TRUE(pool.beside_pending());
  std::vector<int> hits(1000, 0);
  std::vector<int> blocks_seen(pool.max_blocks(), 0);
  for (int round = 0; round < 3; ++round)
    pool.for_blocks(hits.size(), 1, [&](std::size_t block, std::size_t begin, std::size_t end) {
      ++blocks_seen[block];
      for (std::size_t i = begin; i < end; ++i) ++hits[i];
    });
  release = true;
  pool.join_beside();
  EXPECT_FALSE(pool.beside_pending());
  EXPECT_EQ(job_runs, 1);
  EXPECT_EQ(blocks_seen, std::vector<int>(pool.max_blocks(), 3));
  EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 3; }));
  // And once the job is done the worker takes blocks again (the pool stays usable).
  pool.for_blocks(hits.size(), 1, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
  });
  EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 4; }));
}

// A worker takes block after block: while the caller is held in block 0, the worker runs every
// other block of the split (with one block per thread it could run only one, and the caller
// would be left the rest: this test would then fail at its deadline instead of hanging).
TEST(WorkerPool, AWorkerTakesEveryBlockTheCallerHasNot) {
  WorkerPool pool(2);
  const std::size_t blocks = pool.blocks(8000, 1);
  ASSERT_EQ(blocks, 8u);
  std::atomic<std::size_t> others_done{0};
  std::vector<std::thread::id> ran_on(blocks);
  const std::thread::id caller = std::this_thread::get_id();
  bool waited_out = false;
  pool.for_blocks(8000, 1, [&](std::size_t block, std::size_t, std::size_t) {
    ran_on[block] = std::this_thread::get_id();
    if (block != 0) {
      ++others_done;
      return;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (others_done < blocks - 1 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::yield();
    waited_out = others_done < blocks - 1;
  });
  EXPECT_FALSE(waited_out);
  EXPECT_EQ(ran_on[0], caller);
  for (std::size_t b = 1; b < blocks; ++b) EXPECT_NE(ran_on[b], caller) << "block " << b;
}

// A job's exception comes out of join_beside(), on 2 threads and on 1 (where beside() runs the
// job at once); joining with no job is a no-op.
TEST(WorkerPool, RethrowsTheJobBesidesExceptionAtTheJoin) {
  for (int threads : {1, 2}) {
    WorkerPool pool(threads);
    pool.join_beside();
    int runs = 0;
    auto failing = [&] {
      ++runs;
      throw std::runtime_error("write failed");
    };
    pool.beside(failing);
    EXPECT_THROW(pool.join_beside(), std::runtime_error) << threads;
    EXPECT_EQ(runs, 1) << threads;
    auto fine = [&] { ++runs; };
    pool.beside(fine);
    EXPECT_NO_THROW(pool.join_beside()) << threads;
    EXPECT_EQ(runs, 2) << threads;
  }
}

namespace fs = std::filesystem;
using test::FileSizeLimit;
using Strings = std::vector<std::string>;

class Folder {
 public:
  Folder() : path_(fs::temp_directory_path() / ("swarmbox_base_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  /// Everything in the folder, by name.
  Strings names() const {
    Strings names;
    for (const auto& entry : fs::directory_iterator(path_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The message of the RuntimeFailure that `action` throws ("" if it throws none).
template <class Action>
std::string failure_of(Action&& action) {
  try {
    action();
  } catch (const RuntimeFailure& failure) {
    return failure.what();
  }
  return "";
}

// ---------------------------------------------------------------- atomic files

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  const Folder folder;
  write_file_atomically(folder / "a.txt", "first\n");
  EXPECT_EQ(read(folder / "a.txt"), "first\n");
  write_file_atomically(folder / "a.txt", [](std::ostream& out) {
    for (int i = 0; i < 100000; ++i) out << i << '\n';  // larger than the write buffer
  });
  std::ostringstream expected;
  for (int i = 0; i < 100000; ++i) expected << i << '\n';
  EXPECT_EQ(read(folder / "a.txt"), expected.str());
  EXPECT_EQ(folder.names(), Strings{"a.txt"});  // no temporary file left
}

TEST(AtomicFile, PathsThatCannotBeWrittenNameTheFileAndTheReason) {
  const Folder folder;
  write_file_atomically(folder / "plain", "x");
  fs::create_directories(folder / "taken");
  for (const auto& [path, reason] :
       {std::pair{folder / "plain/a.txt", "Not a directory"},
        std::pair{folder / "missing/a.txt", "No such file or directory"},
        std::pair{folder / "taken", "Is a directory"}})  // fails at the rename
    EXPECT_EQ(failure_of([&] { write_file_atomically(path, "y"); }),
              "cannot write " + path + ": " + reason);
  EXPECT_EQ(folder.names(), (Strings{"plain", "taken"}));  // no temporary file left
}

TEST(AtomicFile, AFullDiskKeepsTheOldFileAndLeavesNoTemporaryFile) {
  const Folder folder;
  write_file_atomically(folder / "a.txt", "old");
  std::string message;
  {
    const FileSizeLimit limit(4096);
    message =
        failure_of([&] { write_file_atomically(folder / "a.txt", std::string(100000, 'x')); });
  }
  EXPECT_EQ(message, "cannot write " + (folder / "a.txt") + ": File too large");
  EXPECT_EQ(read(folder / "a.txt"), "old");
  EXPECT_EQ(folder.names(), Strings{"a.txt"});
}

TEST(AtomicFile, AnExceptionWhileWritingRemovesTheTemporaryFile) {
  const Folder folder;
  write_file_atomically(folder / "a.txt", "old");
  EXPECT_THROW(write_file_atomically(folder / "a.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::logic_error("stop");
                                     }),
               std::logic_error);
  EXPECT_EQ(read(folder / "a.txt"), "old");
  EXPECT_EQ(folder.names(), Strings{"a.txt"});
}

TEST(AppendFile, AppendsAndReportsAFullDisk) {
  const Folder folder;
  {
    AppendFile file(folder / "log.csv");
    file.append("a\n");
    file.append("b\n");
  }
  AppendFile file(folder / "log.csv");
  file.append("c\n");
  EXPECT_EQ(read(folder / "log.csv"), "a\nb\nc\n");
  const FileSizeLimit limit(16);
  EXPECT_EQ(failure_of([&] { file.append(std::string(100, 'x')); }),
            "cannot write " + (folder / "log.csv") + ": File too large");
  EXPECT_EQ(failure_of([&] { AppendFile bad(folder / "log.csv/x"); }),
            "cannot write " + (folder / "log.csv/x") + ": Not a directory");
}

// ---------------------------------------------------------------- CSV

// ---------------------------------------------------------------- folder lock

TEST(FolderLock, ASecondWriterIsRefusedNamingTheHoldersPid) {
  const Folder folder;
  const std::string dir = folder / "out";
  std::string refusal;
  {
    const FolderLock lock(dir);
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_EQ(read(dir + "/" + FolderLock::kFileName), std::to_string(::getpid()) + "\n");
    // flock belongs to the open file, so a second lock in this process is refused like one in
    // another process.
    try {
      const FolderLock second(dir);
    } catch (const InputError& error) {
      refusal = error.what();
    }
    EXPECT_TRUE(fs::exists(dir + "/" + FolderLock::kFileName)) << "the refusal took it away";
  }
  EXPECT_EQ(refusal, dir + ": in use by another swarmbox (pid " + std::to_string(::getpid()) +
                         "); wait for it to finish, or choose another output folder");
  // Released: the lock file is gone, and so is the folder the lock made and nothing filled.
  EXPECT_FALSE(fs::exists(dir));
  {
    const FolderLock again(dir);
    write_file_atomically(dir + "/kept.txt", "x");
  }
  EXPECT_EQ(Strings{"kept.txt"}, [&] {
    Strings names;
    for (const auto& entry : fs::directory_iterator(dir))
      names.push_back(entry.path().filename().string());
    return names;
  }());
}

TEST(FolderLock, AStaleLockFileOfADeadProcessBlocksNobody) {
  const Folder folder;
  fs::create_directories(folder / "old");
  write_file_atomically(folder / "old/.swarmbox.lock", "999999\n");  // kill -9 left it
  EXPECT_NO_THROW(FolderLock{folder / "old"});
  EXPECT_TRUE(fs::is_directory(folder / "old"));  // it existed before: not the lock's to remove
  EXPECT_EQ(failure_of([&] { FolderLock{"/proc/swarmbox-no-such/out"}; }).rfind("cannot", 0), 0u);
}

// ---------------------------------------------------------------- folder names, message text

TEST(FolderName, DifferentNamesNeverShareAFolderAndNoneIsSpecial) {
  EXPECT_EQ(folder_name("fig3-formation-travel"), "fig3-formation-travel");
  EXPECT_EQ(folder_name("a b"), "a%20b");
  EXPECT_EQ(folder_name("a|b"), "a%7Cb");
  EXPECT_EQ(folder_name("a%20b"), "a%2520b");
  EXPECT_EQ(folder_name(".."), "%2E.");
  EXPECT_EQ(folder_name(""), "%");
  // Injective over every short name of a few awkward bytes.
  const std::string alphabet = std::string("ab _.%|~*/\0\xff", 12);
  std::set<std::string> folders;
  std::size_t names = 0;
  for (std::size_t n = 0; n <= 3; ++n) {
    std::vector<std::size_t> digits(n, 0);
    while (true) {
      std::string name;
      for (const std::size_t d : digits) name += alphabet[d];
      const std::string folder = folder_name(name);
      EXPECT_TRUE(folders.insert(folder).second) << "two names give " << folder;
      ++names;
      EXPECT_EQ(folder.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_.%"),
                std::string::npos)
          << folder;
      EXPECT_NE(folder[0], '.');
      std::size_t k = 0;
      while (k < n && ++digits[k] == alphabet.size()) digits[k++] = 0;
      if (k == n) break;
    }
  }
  EXPECT_EQ(folders.size(), names);
  EXPECT_LE(folder_name(std::string(kMaxNameBytes, '\xff')).size() + 30, 255u);
}

TEST(MessageText, BoundsAndEscapesWhatItEchoes) {
  EXPECT_EQ(quoted_text("abc"), "\"abc\"");
  EXPECT_EQ(quoted_text(std::string("a\0b", 3)), "\"a\\x00b\"");
  EXPECT_EQ(quoted_text("0.5\xc2\x85"), "\"0.5\\xc2\\x85\"");  // NEL is not a number
  EXPECT_EQ(quoted_text("say \"hi\"\r\n"), "\"say \\\"hi\\\"\\r\\n\"");
  const std::string huge(100'000'000, 'x');
  const std::string shown = shown_text(huge);
  EXPECT_EQ(shown, std::string(kMaxShownBytes, 'x') + "... (100000000 bytes)");
}

TEST(Csv, QuotesOnlyFieldsThatNeedIt) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_record({"a", "b,c", ""}), "a,\"b,c\",");
}

TEST(Csv, ReaderHandlesQuotesLineEndsCrlfAndTornRecords) {
  const Strings awkward{"", "a,b", "say \"hi\"", "two\nlines", "end"};
  std::istringstream in("x,y\r\n" + csv_record(awkward) + "\n\nlast,\"open");
  CsvReader reader(in);
  auto fields = [&] { return Strings(reader.fields().begin(), reader.fields().end()); };
  ASSERT_EQ(reader.next(), CsvReader::Status::record);
  EXPECT_EQ(fields(), (Strings{"x", "y"}));  // CRLF
  EXPECT_EQ(reader.line(), 1u);
  ASSERT_EQ(reader.next(), CsvReader::Status::record);
  EXPECT_EQ(fields(), awkward);
  EXPECT_EQ(reader.line(), 2u);
  ASSERT_EQ(reader.next(), CsvReader::Status::record);  // a blank line: one empty field
  EXPECT_EQ(fields(), Strings{""});
  EXPECT_EQ(reader.line(), 4u);                       // the quoted line end counted
  EXPECT_EQ(reader.next(), CsvReader::Status::torn);  // the quote is never closed
  EXPECT_EQ(reader.line(), 5u);
  EXPECT_EQ(reader.next(), CsvReader::Status::end);

  std::istringstream no_line_end("a,b\nc,d");
  CsvReader second(no_line_end);
  EXPECT_EQ(second.next(), CsvReader::Status::record);
  EXPECT_EQ(second.next(), CsvReader::Status::torn);
  EXPECT_EQ((Strings(second.fields().begin(), second.fields().end())), (Strings{"c", "d"}));
  EXPECT_EQ(second.next(), CsvReader::Status::end);

  std::istringstream strings("p,q\nr");
  EXPECT_EQ(read_csv_record(strings), (Strings{"p", "q"}));
  EXPECT_EQ(read_csv_record(strings), std::nullopt);  // torn
  EXPECT_EQ(read_csv_record(strings), std::nullopt);  // end
}

// ---------------------------------------------------------------- numbers

TEST(NumberText, ShortestPlainFixedAndJson) {
  EXPECT_EQ(shortest_number(0.25), "0.25");
  EXPECT_EQ(shortest_number(1e-7), "1e-07");
  EXPECT_EQ(shortest_number(3.0), "3");
  EXPECT_EQ(shortest_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(1e6), "1000000");
  EXPECT_EQ(number_text(0.001), "0.001");
  EXPECT_EQ(number_text(1e-9), "1e-09");
  EXPECT_EQ(number_text(5e-324), "5e-324");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(fixed_number(1.5, 3), "1.500");
  EXPECT_EQ(fixed_number(-1e-9, 6), "0.000000");  // no "-0.000000"
  EXPECT_EQ(fixed_number(-0.0, 2), "0.00");
  EXPECT_EQ(fixed_number(-2.25, 1), "-2.2");  // round half to even, as printf
  EXPECT_EQ(fixed_number(1e300, 0).size(), 301u);
  EXPECT_EQ(json::number(0.5), "0.5");
  EXPECT_EQ(json::number(-0.0), "0");
  EXPECT_EQ(json::number(std::nan("")), "null");
  EXPECT_EQ(json::number(-1.0 / 0.0), "null");
  EXPECT_EQ(json::number(std::optional<double>{}), "null");
  EXPECT_EQ(significant_number(1234567.0, 6), "1.23457e+06");
  EXPECT_EQ(significant_number(0.5, 3), "0.5");
  EXPECT_EQ(with_minus_sign(significant_number(-0.25, 3)),
            "\xE2\x88\x92"
            "0.25");
  EXPECT_EQ(with_minus_sign("4"), "4");
}

TEST(NumberText, FixedAndSignificantMatchPrintf) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-12.0, 12.0);
  for (int k = 0; k < 20000; ++k) {
    const double value = (k % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(random));
    char buffer[512];
    for (int digits : {1, 3, 6, 17}) {
      std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
      ASSERT_EQ(significant_number(value, digits), buffer) << value;
    }
    for (int decimals : {0, 2, 6}) {
      std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
      std::string expected = buffer;
      if (expected.find_first_not_of("-0.") == std::string::npos && expected[0] == '-')
        expected.erase(0, 1);
      ASSERT_EQ(fixed_number(value, decimals), expected) << value;
    }
  }
}

// ---------------------------------------------------------------- shell words

TEST(ShellQuote, QuotesWordsTheShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_quote("controller.c=4"), "controller.c=4");
  EXPECT_EQ(shell_quote("paper/fig3"), "paper/fig3");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("two words"), "'two words'");
  EXPECT_EQ(shell_quote("name=it's"), "'name=it'\\''s'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  EXPECT_EQ(shell_quote("obstacles=[]"), "'obstacles=[]'");
}

}  // namespace
}  // namespace swarmbox
