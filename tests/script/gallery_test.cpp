// The committed gallery is up to date: docs/make_gallery.sh, run into a scratch folder with the
// built dfrender and dfstrip, gives exactly the committed docs/gallery.md, docs/dfs.md and the
// pixels of every PNG of docs/images/gallery/ and docs/images/dfs/.
#include "files.hpp"
#include "script_checks.hpp"

#include <df/png.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using df::test::read_file;

const fs::path source_dir = DF_SOURCE_DIR;

std::set<std::string> pngs_in(const fs::path& folder) {
    std::set<std::string> names;
    if (fs::is_directory(folder)) {
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (entry.path().extension() == ".png") {
                names.insert(entry.path().filename().string());
            }
        }
    }
    return names;
}

int first_different_line(const std::string& a, const std::string& b) {
    const auto [in_a, in_b] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
    return 1 + static_cast<int>(std::count(a.begin(), in_a, '\n'));
}

const std::string regenerate =
    "the gallery is out of date: if the change is intended, run\n"
    "  docs/make_gallery.sh " DF_BINARY_DIR "\n"
    "look at the pictures that changed, and commit them on their own, saying why they changed";

} // namespace

TEST_CASE("The committed gallery is what docs/make_gallery.sh makes now") {
    std::string pattern = (fs::temp_directory_path() / "dfgallery-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    const fs::path out = pattern;
    const std::string command = "'" + (source_dir / "docs/make_gallery.sh").string() +
                                "' --no-build '" DF_BINARY_DIR "' '" + out.string() + "'";
    // A scratch folder with a picture that differs is kept, for a look at the new picture.
    enum class Keep { No, Yes } keep = Keep::No;
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);

    for (const char* page : {"docs/gallery.md", "docs/dfs.md"}) {
        const std::string made = read_file(out / page);
        const std::string committed = read_file(source_dir / page);
        if (made != committed) {
            FAIL_CHECK(page << " differs from what the script makes now (first at line "
                            << first_different_line(made, committed) << ")\n"
                            << regenerate);
        }
    }
    for (const char* folder : {"docs/images/gallery", "docs/images/dfs"}) {
        const std::set<std::string> made = pngs_in(out / folder);
        const std::set<std::string> committed = pngs_in(source_dir / folder);
        CHECK(made.size() >= 11);
        for (const std::string& name : made) {
            if (committed.count(name) == 0) {
                FAIL_CHECK(folder << "/" << name << " is not committed\n" << regenerate);
            } else if (!(df::read_png((out / folder / name).string()) ==
                         df::read_png((source_dir / folder / name).string()))) {
                FAIL_CHECK(folder << "/" << name << " has other pixels now (the new one is "
                                  << (out / folder / name).string() << ")\n"
                                  << regenerate);
                keep = Keep::Yes;
            }
        }
        for (const std::string& name : committed) {
            if (made.count(name) == 0) {
                FAIL_CHECK(folder << "/" << name << " is no longer made\n" << regenerate);
            }
        }
    }
    if (keep == Keep::No) {
        std::error_code ignored;
        fs::remove_all(out, ignored);
    }
}
