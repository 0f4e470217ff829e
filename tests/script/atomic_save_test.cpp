// Atomic saving: a failure injected at each step (create, set_mode, write, sync, close, rename)
// leaves the old file as it was and no temporary behind; success replaces the file, keeps its
// permissions, and writes through a symbolic link to its target.
#include "files.hpp"
#include "script_checks.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <system_error>

namespace fs = std::filesystem;

namespace {

using df::test::read_file;
using df::test::TemporaryFolder;

enum class Step { None, Create, SetMode, Write, Sync, Close, Rename, SyncDirectory };

// The POSIX steps, with one of them failing (EIO) and a record of what was called.
class FailingFileSystem final : public df::FileSystem {
public:
    explicit FailingFileSystem(Step failing) : failing_(failing) {}
    std::vector<std::string> calls;

    int create_new(const std::string& path) override {
        step(Step::Create, "create");
        return real().create_new(path);
    }
    void set_mode(int descriptor, unsigned mode) override {
        step(Step::SetMode, "set_mode");
        real().set_mode(descriptor, mode);
    }
    void write(int descriptor, std::string_view data) override {
        step(Step::Write, "write");
        // A failed write may have written part of the data first.
        real().write(descriptor, data.substr(0, data.size() / 2));
        real().write(descriptor, data.substr(data.size() / 2));
    }
    void sync(int descriptor) override {
        step(Step::Sync, "sync");
        real().sync(descriptor);
    }
    void close(int descriptor) override {
        if (failing_ == Step::Close) {
            real().close(descriptor); // the descriptor is gone even when close reports an error
        }
        step(Step::Close, "close");
        real().close(descriptor);
    }
    void rename(const std::string& from, const std::string& to) override {
        step(Step::Rename, "rename");
        real().rename(from, to);
    }
    void remove(const std::string& path) override {
        calls.push_back("remove");
        real().remove(path);
    }
    void sync_directory(const std::string& directory) override {
        step(Step::SyncDirectory, "sync_directory");
        real().sync_directory(directory);
    }

private:
    static df::FileSystem& real() { return df::posix_file_system(); }
    void step(Step s, const char* name) {
        calls.push_back(name);
        if (s == failing_) {
            throw std::system_error(EIO, std::generic_category(), name);
        }
    }
    Step failing_;
};

void write(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

} // namespace

TEST_CASE("An atomic save replaces the file and leaves no temporary") {
    TemporaryFolder folder("dfscript");
    const fs::path target = folder.path / "scene.dfs";
    write(target, "old");
    FailingFileSystem file_system(Step::None);
    df::write_file_atomically(target.string(), "new contents", file_system);
    CHECK(read_file(target) == "new contents");
    CHECK(folder.names() == std::vector<std::string>{"scene.dfs"});
    CHECK(file_system.calls == std::vector<std::string>{"create", "set_mode", "write", "sync",
                                                        "close", "rename", "sync_directory"});
    // A file that did not exist is created, and has no old mode to keep.
    FailingFileSystem fresh_system(Step::None);
    df::write_file_atomically((folder.path / "fresh.dfs").string(), "x", fresh_system);
    CHECK(read_file(folder.path / "fresh.dfs") == "x");
    CHECK(std::find(fresh_system.calls.begin(), fresh_system.calls.end(), "set_mode") ==
          fresh_system.calls.end());
}

TEST_CASE("A failure at any step before the rename leaves the old file and no temporary") {
    for (Step failing :
         {Step::Create, Step::SetMode, Step::Write, Step::Sync, Step::Close, Step::Rename}) {
        CAPTURE(static_cast<int>(failing));
        TemporaryFolder folder("dfscript");
        const fs::path target = folder.path / "scene.dfs";
        write(target, "old contents");
        FailingFileSystem file_system(failing);
        CHECK_THROWS_AS(df::write_file_atomically(target.string(), "new", file_system),
                        std::system_error);
        CHECK(read_file(target) == "old contents");
        CHECK(folder.names() == std::vector<std::string>{"scene.dfs"});
        if (failing != Step::Create) {
            CHECK(file_system.calls.back() == "remove");
        }
    }
}

TEST_CASE("A failed sync of the folder is reported with the new file in place") {
    TemporaryFolder folder("dfscript");
    const fs::path target = folder.path / "scene.dfs";
    write(target, "old");
    FailingFileSystem file_system(Step::SyncDirectory);
    CHECK_THROWS_AS(df::write_file_atomically(target.string(), "new", file_system),
                    std::system_error);
    CHECK(read_file(target) == "new");
    CHECK(folder.names() == std::vector<std::string>{"scene.dfs"});
}

TEST_CASE("save_scene_file writes a script that loads back the same display file") {
    TemporaryFolder folder("dfscript");
    const fs::path target = folder.path / "saved.dfs";
    const df::Scene scene = df_test::load_body("size 64 48\ncreate 2\ncircle 10 10 4\nclose\n");
    df::save_scene_file(target.string(), scene.file, scene.view);
    const df::Scene loaded = df::load_scene_file(target.string());
    CHECK(loaded.file == scene.file);
    CHECK(loaded.view == scene.view);
}

TEST_CASE("A save into a folder that does not exist fails and creates nothing") {
    CHECK_THROWS_AS(df::write_file_atomically("/nonexistent-folder-dfs/x.dfs", "x"),
                    std::system_error);
}

namespace {

unsigned mode_of(const fs::path& path) {
    struct stat status {};
    REQUIRE(::stat(path.c_str(), &status) == 0);
    return static_cast<unsigned>(status.st_mode) & 07777u;
}

} // namespace

TEST_CASE("An atomic save keeps the permissions of the file it replaces") {
    for (const unsigned mode : {0600u, 0640u, 0755u, 0444u}) {
        CAPTURE(mode);
        TemporaryFolder folder("dfscript");
        const fs::path target = folder.path / "scene.dfs";
        write(target, "old");
        REQUIRE(::chmod(target.c_str(), static_cast<mode_t>(mode)) == 0);
        df::write_file_atomically(target.string(), "new");
        CHECK(read_file(target) == "new");
        CHECK(mode_of(target) == mode);
        CHECK(folder.names() == std::vector<std::string>{"scene.dfs"});
    }
}

TEST_CASE("An atomic save gives a new file the permissions of the umask") {
    TemporaryFolder folder("dfscript");
    const mode_t mask = ::umask(022);
    df::write_file_atomically((folder.path / "new.dfs").string(), "x");
    ::umask(mask);
    CHECK(mode_of(folder.path / "new.dfs") == 0644u);
}

TEST_CASE("An atomic save through a symbolic link replaces its target and keeps the link") {
    TemporaryFolder folder("dfscript");
    fs::create_directory(folder.path / "real");
    const fs::path target = folder.path / "real" / "scene.dfs";
    write(target, "old");
    REQUIRE(::chmod(target.c_str(), 0640) == 0);
    // a relative link, read from the link's folder, and a link to that link
    fs::create_symlink("real/scene.dfs", folder.path / "link.dfs");
    fs::create_symlink(folder.path / "link.dfs", folder.path / "link2.dfs");

    df::write_file_atomically((folder.path / "link.dfs").string(), "new");
    CHECK(fs::is_symlink(folder.path / "link.dfs"));
    CHECK(fs::read_symlink(folder.path / "link.dfs") == "real/scene.dfs");
    CHECK(read_file(target) == "new");
    CHECK(mode_of(target) == 0640u);

    df::write_file_atomically((folder.path / "link2.dfs").string(), "newer");
    CHECK(fs::is_symlink(folder.path / "link2.dfs"));
    CHECK(fs::is_symlink(folder.path / "link.dfs"));
    CHECK(read_file(target) == "newer");
    CHECK(mode_of(target) == 0640u);
    // the temporaries were made next to the target, and are gone
    CHECK(folder.names() == std::vector<std::string>{"link.dfs", "link2.dfs", "real"});
    CHECK(fs::directory_iterator(folder.path / "real")->path().filename() == "scene.dfs");
}

TEST_CASE("An atomic save through a dangling symbolic link creates its target") {
    TemporaryFolder folder("dfscript");
    fs::create_symlink("missing.dfs", folder.path / "link.dfs");
    df::write_file_atomically((folder.path / "link.dfs").string(), "x");
    CHECK(fs::is_symlink(folder.path / "link.dfs"));
    CHECK(read_file(folder.path / "missing.dfs") == "x");
}

TEST_CASE("An atomic save through a loop of symbolic links fails and changes nothing") {
    TemporaryFolder folder("dfscript");
    fs::create_symlink("b.dfs", folder.path / "a.dfs");
    fs::create_symlink("a.dfs", folder.path / "b.dfs");
    CHECK_THROWS_AS(df::write_file_atomically((folder.path / "a.dfs").string(), "x"),
                    std::system_error);
    CHECK(folder.names() == std::vector<std::string>{"a.dfs", "b.dfs"});
}

TEST_CASE("A failure through a symbolic link leaves the target and the link as they were") {
    TemporaryFolder folder("dfscript");
    write(folder.path / "scene.dfs", "old");
    fs::create_symlink("scene.dfs", folder.path / "link.dfs");
    FailingFileSystem file_system(Step::Rename);
    CHECK_THROWS_AS(
        df::write_file_atomically((folder.path / "link.dfs").string(), "new", file_system),
        std::system_error);
    CHECK(fs::is_symlink(folder.path / "link.dfs"));
    CHECK(read_file(folder.path / "scene.dfs") == "old");
    CHECK(folder.names() == std::vector<std::string>{"link.dfs", "scene.dfs"});
}
