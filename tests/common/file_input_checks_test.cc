// common::require_regular_file / describe_file_type (common/file_input_checks.h) and
// common::printable (common/errors.h) on the inputs a hostile user gives.
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/text.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "file-input-checks" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const fs::path& p, const std::string& what) {
  try {
    common::require_regular_file(p, what);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FileInputChecks, EachKindOfNonRegularFileIsNamedWithTheOptionAndThePath) {
  const fs::path d = scratch("kinds");
  std::ofstream(d / "plain.csv") << "a\n1\n";
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0644), 0);
  fs::create_directories(d / "folder");
  fs::create_symlink(d / "b", d / "a");
  fs::create_symlink(d / "a", d / "b");
  fs::create_symlink(d / "nowhere.csv", d / "dangling");
  fs::create_symlink(d / "plain.csv", d / "link-to-plain");

  EXPECT_EQ(error_of(d / "plain.csv", "--dtv"), "accepted");
  EXPECT_EQ(error_of(d / "link-to-plain", "--dtv"), "accepted") << "links are resolved";
  const std::string p = d.string();
  EXPECT_EQ(error_of(d / "pipe", "--mesh"),
            "--mesh '" + p + "/pipe' is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(error_of(d / "folder", "--mesh"),
            "--mesh '" + p + "/folder' is a directory, not a regular file");
  EXPECT_EQ(error_of("/dev/null", "--history"),
            "--history '/dev/null' is a character device, not a regular file");
  EXPECT_EQ(error_of(d / "a", "parameter file"),
            "parameter file '" + p +
                "/a' cannot be read: it is a symbolic-link loop (too many levels of symbolic "
                "links)");
  EXPECT_EQ(error_of(d / "dangling", "--sensors"),
            "--sensors '" + p +
                "/dangling' cannot be read: it is a symbolic link to a missing "
                "file ('" +
                p + "/nowhere.csv')");
  EXPECT_EQ(error_of(d / "missing.csv", "--dtvT"), "--dtvT '" + p + "/missing.csv' does not exist");
  EXPECT_EQ(error_of(d / "plain.csv" / "below", "--dtvT"),
            "--dtvT '" + p + "/plain.csv/below' does not exist");
  EXPECT_EQ(error_of("", "--dtvT"), "--dtvT: empty file name");
  EXPECT_EQ(common::describe_file_type(d / "folder"), "a directory");
  EXPECT_EQ(common::describe_file_type(d / "plain.csv"), "a regular file");
  EXPECT_EQ(common::describe_file_type(d / "missing"), "missing");
}

TEST(FileInputChecks, ThePathInTheMessageIsPrintable) {
  const fs::path d = scratch("printable");
  EXPECT_EQ(error_of(d / "a\x1b[31m", "--dtv"),
            "--dtv '" + d.string() + "/a\\x1b[31m' does not exist");
}

TEST(Printable, KeepsWellFormedUtf8AndEscapesEverythingElse) {
  // Readable text a user writes: unchanged.
  EXPECT_EQ(common::printable("30°C"), "30°C");
  EXPECT_EQ(common::printable("Prüfstand Müller.prm"), "Prüfstand Müller.prm");
  EXPECT_EQ(common::printable("€ 日本 \xF0\x9F\x98\x80"), "€ 日本 \xF0\x9F\x98\x80"); // 2-4 bytes
  EXPECT_EQ(common::printable("plain ASCII ~"), "plain ASCII ~");
  // Control bytes, as before.
  EXPECT_EQ(common::printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(common::printable("a\tb\x7f"), "a\\x09b\\x7f");
  // Not UTF-8: each offending byte as \xNN, the rest kept.
  EXPECT_EQ(common::printable("30\xb0"
                              "C"),
            "30\\xb0C"); // Latin-1 degree sign
  EXPECT_EQ(common::printable("M\xfcller"), "M\\xfcller");
  EXPECT_EQ(common::printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(common::printable("ab\xc3"), "ab\\xc3");                        // cut at the end
  EXPECT_EQ(common::printable("\xe2\x82x"), "\\xe2\\x82x");                 // cut in the middle
  EXPECT_EQ(common::printable("\xc0\xaf"), "\\xc0\\xaf");                   // overlong '/'
  EXPECT_EQ(common::printable("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");          // overlong, 3 bytes
  EXPECT_EQ(common::printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");          // a UTF-16 surrogate
  EXPECT_EQ(common::printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80"); // above U+10FFFF
  EXPECT_EQ(common::printable("\x80"), "\\x80");                            // a lone continuation
  // C1 control characters (well-formed, but controls): escaped.
  EXPECT_EQ(common::printable("a\xc2\x9b"
                              "31m"),
            "a\\xc2\\x9b31m");
  EXPECT_EQ(common::printable("\xc2\xa0"), "\xc2\xa0"); // no-break space: printable
}

// Fifth probe: a run named "abc" U+202E "dcba" reached stderr and report.md raw, displayed as
// "abcabcd" (a right-to-left override reorders what follows it). Every Unicode bidirectional
// control is escaped like a C1 control, byte by byte; the characters next to them are kept.
TEST(Printable, EscapesTheUnicodeBidirectionalControls) {
  EXPECT_EQ(common::printable("abc\u202e"
                              "dcba"),
            "abc\\xe2\\x80\\xaedcba");
  for (const char* c : {"\u202a", "\u202b", "\u202c", "\u202d", "\u202e", "\u2066", "\u2067",
                        "\u2068", "\u2069", "\u200e", "\u200f", "\u061c"}) {
    const std::string s = common::printable(c);
    EXPECT_EQ(s.find_first_of("\x80\x81\x8e\x8f\x9c\xa6\xa7\xa8\xa9\xaa\xab\xac\xad\xae"),
              std::string::npos)
        << s;
    EXPECT_EQ(s.size(), 4 * std::string(c).size()) << s; // each byte as \xNN
  }
  // Neighbours of the controls in their blocks are text: zero-width joiner U+200D, en dash
  // U+2013, the narrow no-break space U+202F, the word joiner U+2060, Arabic U+061B.
  for (const char* c : {"\u200d", "\u2013", "\u202f", "\u2060", "\u061b"})
    EXPECT_EQ(common::printable(c), c);
}

// Characters, not bytes, with the decoder printable() uses: a byte that is not UTF-8 counts one,
// as printable() shows it as one escape.
TEST(Utf8, CountsCharactersWithEachInvalidByteAsOne) {
  EXPECT_EQ(common::utf8_length(""), 0u);
  EXPECT_EQ(common::utf8_length("rig 7"), 5u);
  EXPECT_EQ(common::utf8_length("30°C"), 4u);                    // 5 bytes
  EXPECT_EQ(common::utf8_length("€ 日本 \xF0\x9F\x98\x80"), 6u); // 2-4 byte sequences
  EXPECT_EQ(common::utf8_length("M\xfcller"), 6u);               // Latin-1
  EXPECT_EQ(common::utf8_length("\x80\x80"), 2u);                // lone continuations
  EXPECT_EQ(common::utf8_length("ab\xe2\x82"), 4u);              // a cut sequence: 2 bytes
  EXPECT_EQ(common::utf8_length("\xc0\xaf"), 2u);                // overlong
  EXPECT_EQ(common::utf8_sequence_length("\xe2\x82\xac", 0), 3u);
  EXPECT_EQ(common::utf8_sequence_length("\xe2\x82", 0), 0u);
  // Each invalid byte is one \xNN of printable(): the counts agree on such text.
  const std::string bad = "\xff\xfe\x80";
  EXPECT_EQ(common::utf8_length(bad), common::printable(bad).size() / 4);
}

// Fifth probe: run.json's name 'a|b`c*d_<script>' gave report.md's run table an extra cell.
// markdown_text escapes what Markdown gives a meaning, after printable().
TEST(MarkdownText, EscapesEveryCharacterMarkdownGivesAMeaning) {
  EXPECT_EQ(common::markdown_text("a|b`c*d_<script>"), "a\\|b\\`c\\*d\\_\\<script\\>");
  EXPECT_EQ(common::markdown_text("[x](y) ~~s~~ #1 &amp; $x$ \\"),
            "\\[x\\](y) \\~\\~s\\~\\~ \\#1 \\&amp; \\$x\\$ \\\\");
  // Plain text and UTF-8 unchanged; controls as printable() shows them, its backslash escaped.
  EXPECT_EQ(common::markdown_text("stop 45 bar, 1200 rpm (°C)."), "stop 45 bar, 1200 rpm (°C).");
  EXPECT_EQ(common::markdown_text("a\nb"), "a\\\\x0ab");
  // A table cell keeps its cell: no '|' left unescaped.
  const std::string cell = common::markdown_text("x|y||z");
  for (std::size_t i = 0; i < cell.size(); ++i) {
    if (cell[i] == '|') {
      EXPECT_EQ(cell[i - 1], '\\') << cell;
    }
  }
}

// common::same_file: a file given by an option and by a parameter entry is one file whatever
// its spelling (relative or absolute, "./", "..", a symbolic link, a hard link); two different
// files, or a missing one beside an existing one, are not.
TEST(SameFile, OneFileUnderEverySpellingAndTwoFilesAreTwo) {
  const fs::path d = scratch("same");
  std::ofstream(d / "a.csv") << "a\n1\n";
  std::ofstream(d / "b.csv") << "a\n1\n";
  fs::create_directories(d / "sub");
  fs::create_symlink(d / "a.csv", d / "sub/link.csv");
  fs::create_hard_link(d / "a.csv", d / "hard.csv");
  EXPECT_TRUE(common::same_file(d / "a.csv", d / "a.csv"));
  EXPECT_TRUE(common::same_file(d / "a.csv", d / "sub/../a.csv"));
  EXPECT_TRUE(common::same_file(d / "a.csv", d / "./sub/link.csv"));
  EXPECT_TRUE(common::same_file(d / "hard.csv", d / "a.csv"));
  const fs::path here = fs::current_path();
  fs::current_path(d);
  EXPECT_TRUE(common::same_file("a.csv", d / "a.csv"));
  EXPECT_TRUE(common::same_file("sub/link.csv", "./a.csv"));
  fs::current_path(here);
  // Same content, other file; a missing name (nothing to compare but its path).
  EXPECT_FALSE(common::same_file(d / "a.csv", d / "b.csv"));
  EXPECT_FALSE(common::same_file(d / "a.csv", d / "missing.csv"));
  EXPECT_TRUE(common::same_file(d / "missing.csv", d / "sub/../missing.csv"));
}

} // namespace
