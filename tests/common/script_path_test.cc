// common::find_script: a build tree finds the figure scripts of the checkout it was configured
// from by an absolute path, whatever the compiler was given as the source file's name (a
// compiler launcher such as ccache with CCACHE_BASEDIR makes __FILE__ relative: the figure
// scripts were then looked up relative to the working directory and not found).
#include "common/script_path.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

TEST(ScriptPath, SourceTreeIsTheAbsoluteCheckoutTheBuildWasConfiguredFrom) {
  const fs::path root = common::source_tree();
  EXPECT_TRUE(root.is_absolute()) << root;
  EXPECT_EQ(fs::canonical(root), fs::canonical(BRAKE_SOURCE_DIR));
  EXPECT_TRUE(fs::is_regular_file(root / "CMakeLists.txt")) << root;
}

TEST(ScriptPath, FindsEveryFigureScriptOfTheCheckoutFromAnyWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(fs::temp_directory_path()); // the scripts must not be found relative to it
  for (const char* rel : {"judder/scripts/plot_judder.py", "pipeline/scripts/plot_report.py",
                          "closeloop/scripts/plot_close_loop.py",
                          "fe_thermal/tei/scripts/plot_tei.py"}) {
    const fs::path name = fs::path(rel).filename();
    const fs::path found = common::find_script(name.string(), rel);
    EXPECT_TRUE(found.is_absolute()) << rel << " -> '" << found.string() << "'";
    EXPECT_TRUE(fs::is_regular_file(found)) << rel << " -> '" << found.string() << "'";
  }
  fs::current_path(before);
}

TEST(ScriptPath, AScriptThatIsNowhereIsAnEmptyPath) {
  EXPECT_TRUE(common::find_script("no_such_script.py", "pipeline/scripts/no_such_script.py").empty());
}
