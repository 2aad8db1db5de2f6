// Nothing is lost when mmm writes a file: a failed write (file size limit, a full device) exits 1
// with the target's name and leaves the old file byte for byte; symlinks, FIFOs, devices, "-",
// directories and read-only files are each treated as docs/commands.md's "Outputs" says; an
// interrupted run leaves no temporary file; --clean removes the stale frames of a longer run.
#include <fcntl.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "demo_assets.hpp"
#include "run_mmm.hpp"
#include "sequence.hpp"

namespace mmm::test {
namespace {

namespace fs = std::filesystem;

class OutputSafety : public ::testing::Test {
protected:
    TempDir dir;
    void SetUp() override { ASSERT_EQ(cli::write_demo_assets(dir.path()), ""); }
    RunResult mmm(const std::vector<std::string>& args, const RunOptions& options = {}) {
        return run_mmm(args, dir.path(), options);
    }
    /// The files the demo assets put in the folder, plus `more`, sorted: what list_dir must
    /// show when a run left nothing behind (no hidden .NAME.tmpPID-N.EXT).
    static std::vector<std::string> assets_and(std::vector<std::string> more) {
        std::vector<std::string> names{"bricks.png", "checker.png", "cube.mtl", "cube.obj", "scene.json", "twisted.mtl",
                                       "twisted.obj"};
        names.insert(names.end(), more.begin(), more.end());
        std::sort(names.begin(), names.end());
        return names;
    }
    static std::vector<std::string> render_args(const std::string& out, const std::string& size = "512x512") {
        return {"render", "cube.obj", "twisted.obj", "--t", "0.5", "--size", size, "-q", "-o", out};
    }
    static std::vector<std::string> morph_args(const std::string& out) {
        return {"morph", "cube.obj", "twisted.obj", "--t", "0.5", "-q", "-o", out};
    }
};

/// A limit smaller than a 512x512 PNG of the demo (about 100 KB) and than its morphed OBJ
/// (about 1.8 KB), larger than anything mmm prints.
constexpr std::uint64_t k_small_limit = 1024;

TEST_F(OutputSafety, RenderOverTheFileSizeLimitFailsAndKeepsTheOldFile) {
    write_text(dir / "x.png", "OLD\n");
    const RunResult r = mmm(render_args("x.png"), RunOptions{k_small_limit, {}});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "x.png: error: cannot write x.png: File too large [output-unwritable]\n");
    EXPECT_EQ(read_text(dir / "x.png"), "OLD\n");
    EXPECT_EQ(list_dir(dir.path()), assets_and({"x.png"}));
}

TEST_F(OutputSafety, JpegOverTheFileSizeLimitLeavesNoTemporary) {
    // libjpeg reports this write error itself and calls exit(1); the cleanup at exit still
    // removes the temporary file.
    write_text(dir / "x.jpg", "OLD\n");
    const RunResult r = mmm(render_args("x.jpg"), RunOptions{k_small_limit, {}});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err, "");
    EXPECT_EQ(read_text(dir / "x.jpg"), "OLD\n");
    EXPECT_EQ(list_dir(dir.path()), assets_and({"x.jpg"}));
}

TEST_F(OutputSafety, MorphOverTheFileSizeLimitFailsAndKeepsTheOldFile) {
    write_text(dir / "m.obj", "OLD\n");
    const RunResult r = mmm(morph_args("m.obj"), RunOptions{k_small_limit, {}});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "m.obj: error: cannot write m.obj: File too large [output-unwritable]\n");
    EXPECT_EQ(read_text(dir / "m.obj"), "OLD\n");
    EXPECT_EQ(list_dir(dir.path()), assets_and({"m.obj"}));
}

TEST_F(OutputSafety, SequenceOverTheFileSizeLimitFailsAndKeepsTheOldFrame) {
    write_text(dir / "seq/frame_0000.png", "OLD\n");
    const RunResult r = mmm({"sequence", "cube.obj", "twisted.obj", "--frames", "3", "--size", "512x512", "-o", "seq"},
                            RunOptions{k_small_limit, {}});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "seq/frame_0000.png: error: cannot write seq/frame_0000.png: File too large [output-unwritable]\n");
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(read_text(dir / "seq/frame_0000.png"), "OLD\n");
    EXPECT_EQ(list_dir(dir / "seq"), std::vector<std::string>{"frame_0000.png"});
}

TEST_F(OutputSafety, AFullDeviceIsAnError) {
    const RunResult r = mmm(morph_args("/dev/full"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "/dev/full: error: cannot write /dev/full: No space left on device [output-unwritable]\n");
    struct stat st;
    ASSERT_EQ(stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    EXPECT_EQ(list_dir(dir.path()), assets_and({}));
}

TEST_F(OutputSafety, AnImageThroughASymlinkToAFullDeviceIsAnError) {
    fs::create_symlink("/dev/full", dir / "full.png");
    const RunResult r = mmm(render_args("full.png", "64x64"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "full.png: error: cannot write full.png: No space left on device [output-unwritable]\n");
    EXPECT_TRUE(fs::is_symlink(dir / "full.png"));
    EXPECT_EQ(list_dir(dir.path()), assets_and({"full.png"}));
}

/// Reads a FIFO to its end on a thread while mmm writes it.
class FifoReader {
public:
    explicit FifoReader(const fs::path& fifo)
        : thread_([this, fifo] {
              const int fd = open(fifo.c_str(), O_RDONLY);
              char buffer[65536];
              for (ssize_t n; fd >= 0 && (n = read(fd, buffer, sizeof buffer)) > 0;) bytes_.append(buffer, static_cast<std::size_t>(n));
              if (fd >= 0) close(fd);
          }) {}
    std::string finish() {
        thread_.join();
        return bytes_;
    }

private:
    std::string bytes_;
    std::thread thread_;
};

TEST_F(OutputSafety, AFifoIsWrittenAsAStreamAndStaysAFifo) {
    ASSERT_EQ(mkfifo((dir / "f.obj").c_str(), 0644), 0);
    FifoReader reader(dir / "f.obj");
    const RunResult r = mmm(morph_args("f.obj"));
    const std::string streamed = reader.finish();
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    ASSERT_EQ(mmm(morph_args("plain.obj")).exit_code, 0);
    EXPECT_EQ(streamed, read_text(dir / "plain.obj"));
    EXPECT_TRUE(fs::is_fifo(dir / "f.obj"));
    EXPECT_EQ(list_dir(dir.path()), assets_and({"f.obj", "plain.obj"}));
}

TEST_F(OutputSafety, AnImageToAFifoIsTheImageFilesBytes) {
    ASSERT_EQ(mkfifo((dir / "f.png").c_str(), 0644), 0);
    FifoReader reader(dir / "f.png");
    const RunResult r = mmm(render_args("f.png", "64x64"));
    const std::string streamed = reader.finish();
    EXPECT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(mmm(render_args("plain.png", "64x64")).exit_code, 0);
    EXPECT_EQ(streamed, read_text(dir / "plain.png"));
    EXPECT_TRUE(fs::is_fifo(dir / "f.png"));
    EXPECT_EQ(list_dir(dir.path()), assets_and({"f.png", "plain.png"}));
}

TEST_F(OutputSafety, MorphToDashWritesTheObjToStandardOutput) {
    const RunResult r = mmm({"morph", "cube.obj", "twisted.obj", "--t", "0.5", "-o", "-"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    ASSERT_EQ(mmm(morph_args("plain.obj")).exit_code, 0);
    EXPECT_EQ(r.out, read_text(dir / "plain.obj"));  // the OBJ and nothing else, no "wrote" line
    EXPECT_EQ(list_dir(dir.path()), assets_and({"plain.obj"}));
}

TEST_F(OutputSafety, AnImageToDashIsRefusedBeforeRendering) {
    const RunResult r = mmm(render_args("-"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "-: error: cannot tell the format of -: write images to a file whose extension names the format [output-unwritable]\n");
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(list_dir(dir.path()), assets_and({}));
}

TEST_F(OutputSafety, ASymlinkIsFollowedAndStaysALink) {
    write_text(dir / "real/target.png", "OLD\n");
    fs::create_symlink("real/target.png", dir / "link.png");
    const RunResult r = mmm(render_args("link.png", "64x64"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(fs::read_symlink(dir / "link.png"), fs::path("real/target.png"));
    ASSERT_EQ(mmm(render_args("plain.png", "64x64")).exit_code, 0);
    EXPECT_EQ(read_text(dir / "real/target.png"), read_text(dir / "plain.png"));
    EXPECT_EQ(list_dir(dir.path()), assets_and({"link.png", "plain.png", "real"}));
    EXPECT_EQ(list_dir(dir / "real"), std::vector<std::string>{"target.png"});
}

TEST_F(OutputSafety, ADirectoryIsRefused) {
    fs::create_directory(dir / "d.png");
    const RunResult r = mmm(render_args("d.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "d.png: error: is a directory [output-unwritable]\n");
    EXPECT_TRUE(fs::is_directory(dir / "d.png"));
    EXPECT_EQ(list_dir(dir / "d.png"), std::vector<std::string>{});
}

TEST_F(OutputSafety, AReadOnlyFileIsReplacedOnlyWithForce) {
    for (const std::string name : {"ro.png", "ro.obj"}) {
        write_text(dir / name, "OLD\n");
        fs::permissions(dir / name, fs::perms::owner_read | fs::perms::group_read);
        const bool image = name == "ro.png";
        std::vector<std::string> args = image ? render_args(name, "64x64") : morph_args(name);
        const RunResult refused = mmm(args);
        EXPECT_EQ(refused.exit_code, 1) << name;
        EXPECT_EQ(refused.err, name + ": error: read-only file (use --force to replace it) [output-unwritable]\n");
        EXPECT_EQ(read_text(dir / name), "OLD\n");

        args.push_back("--force");
        const RunResult forced = mmm(args);
        EXPECT_EQ(forced.exit_code, 0) << forced.err;
        EXPECT_EQ(forced.err, "");
        EXPECT_NE(read_text(dir / name), "OLD\n");
        // The replacement keeps the permissions of the file it replaced.
        EXPECT_EQ(fs::status(dir / name).permissions(), fs::perms::owner_read | fs::perms::group_read);
    }
    ASSERT_EQ(mmm(render_args("plain.png", "64x64")).exit_code, 0);
    EXPECT_EQ(read_text(dir / "ro.png"), read_text(dir / "plain.png"));
    EXPECT_EQ(list_dir(dir.path()), assets_and({"plain.png", "ro.obj", "ro.png"}));
}

TEST_F(OutputSafety, DiffOutputToAReadOnlyFileIsRefusedBeforeComparing) {
    write_text(dir / "ro.png", "OLD\n");
    fs::permissions(dir / "ro.png", fs::perms::owner_read);
    const std::vector<std::string> args{"diff", "checker.png", "checker.png", "-q", "-o", "ro.png"};
    const RunResult refused = mmm(args);
    EXPECT_EQ(refused.exit_code, 1);  // an output that cannot be written, as for every command
    EXPECT_EQ(refused.err, "ro.png: error: read-only file (use --force to replace it) [output-unwritable]\n");
    EXPECT_EQ(read_text(dir / "ro.png"), "OLD\n");
    std::vector<std::string> forced_args = args;
    forced_args.push_back("--force");
    const RunResult forced = mmm(forced_args);
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
    EXPECT_NE(pixel_hash(dir / "ro.png"), "unreadable");
    EXPECT_EQ(list_dir(dir.path()), assets_and({"ro.png"}));
}

/// Waits (a bounded while, not a timing assertion) until `path` exists.
bool appears(const fs::path& path) {
    for (int i = 0; i < 6000; ++i) {
        if (fs::exists(path)) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

/// Waits (a bounded while) until the pipe behind `fd` holds as much as it can.
bool fills_up(int fd) {
    const int capacity = fcntl(fd, F_GETPIPE_SZ);
    for (int i = 0; i < 6000; ++i) {
        int queued = 0;
        if (ioctl(fd, FIONREAD, &queued) == 0 && queued >= capacity) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

TEST_F(OutputSafety, SigtermDuringASequenceLeavesNoTemporary) {
    MmmProcess p({"sequence", "cube.obj", "twisted.obj", "--frames", "100000", "--size", "256x256", "-q", "-o", "seq"},
                 dir.path());
    ASSERT_TRUE(appears(dir / "seq/frame_0000.png"));
    p.signal(SIGTERM);
    const RunResult r = p.wait();
    EXPECT_EQ(r.exit_code, 128 + SIGTERM);
    const std::vector<std::string> left = list_dir(dir / "seq");
    ASSERT_FALSE(left.empty());
    for (std::size_t k = 0; k < left.size(); ++k) EXPECT_EQ(left[k], cli::frame_name(static_cast<int>(k), "png"));
}

TEST_F(OutputSafety, SigtermWhileAFrameIsBeingWrittenRemovesItsTemporary) {
    // Frame 1 is a FIFO nobody reads: mmm blocks writing it, with the frame's temporary file (if
    // its encoder needs one) alive, when the signal comes.
    TempDir tmpdir;
    fs::create_directory(dir / "seq");
    ASSERT_EQ(mkfifo((dir / "seq/frame_0001.png").c_str(), 0644), 0);
    MmmProcess p({"sequence", "cube.obj", "twisted.obj", "--frames", "3", "--size", "1024x1024", "-q", "-o", "seq"},
                 dir.path(), RunOptions{0, tmpdir.path()});
    // Opening the read end returns once mmm has opened the write end: it is writing frame 1.
    const int fd = open((dir / "seq/frame_0001.png").c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    // A full pipe means mmm is blocked in the middle of the frame (the PNG is bigger than the
    // pipe), so the signal comes during the write, not after it.
    ASSERT_TRUE(fills_up(fd));
    p.signal(SIGTERM);
    const RunResult r = p.wait();
    EXPECT_EQ(r.exit_code, 128 + SIGTERM);
    std::string streamed;
    char buffer[65536];
    for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) streamed.append(buffer, static_cast<std::size_t>(n));
    EXPECT_EQ(streamed.size(), static_cast<std::size_t>(fcntl(fd, F_GETPIPE_SZ)));
    EXPECT_EQ(streamed.substr(0, 4), "\x89PNG");
    close(fd);
    EXPECT_EQ(list_dir(dir / "seq"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png"}));
    EXPECT_TRUE(fs::is_fifo(dir / "seq/frame_0001.png"));
    EXPECT_EQ(list_dir(tmpdir.path()), std::vector<std::string>{});
}

TEST_F(OutputSafety, ShorterSequenceWarnsOfStaleFramesAndCleanRemovesOnlyThem) {
    const std::vector<std::string> seq{"sequence", "cube.obj", "twisted.obj", "--size", "16x16", "-q", "-o", "seq", "--frames"};
    auto with = [&seq](std::vector<std::string> more) {
        std::vector<std::string> args = seq;
        args.insert(args.end(), more.begin(), more.end());
        return args;
    };
    ASSERT_EQ(mmm(with({"5"})).exit_code, 0);
    // Names that only look like frames, and frames of another format, are not this run's.
    for (const char* other : {"frame_9.png", "frame_0007.exr", "frame_0008.png.bak", "notes.txt"}) write_text(dir / "seq" / other, "keep");

    const RunResult warned = mmm(with({"3"}));
    EXPECT_EQ(warned.exit_code, 0);
    EXPECT_EQ(warned.err, "seq: warning: 2 stale frames from an earlier run remain (frame_0003.png to frame_0004.png); "
                          "--clean removes them [stale-output]\n");
    EXPECT_EQ(list_dir(dir / "seq"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                                               "frame_0003.png", "frame_0004.png", "frame_0007.exr",
                                                               "frame_0008.png.bak", "frame_9.png", "notes.txt"}));

    const RunResult cleaned = run_mmm({"sequence", "cube.obj", "twisted.obj", "--size", "16x16", "--frames", "3", "-o", "seq", "--clean"}, dir.path());
    EXPECT_EQ(cleaned.exit_code, 0);
    EXPECT_EQ(cleaned.err, "");
    EXPECT_EQ(cleaned.out, "[1/3] seq/frame_0000.png\n[2/3] seq/frame_0001.png\n[3/3] seq/frame_0002.png\n"
                           "removed 2 stale frames from seq\n");
    EXPECT_EQ(list_dir(dir / "seq"), (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                                               "frame_0007.exr", "frame_0008.png.bak", "frame_9.png",
                                                               "notes.txt"}));
    EXPECT_EQ(read_text(dir / "seq/frame_9.png"), "keep");
}

/// The PID of a process that has ended (forked, exited, reaped): what a SIGKILLed writer leaves.
long pid_of_a_gone_process() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

TEST_F(OutputSafety, StaleTemporariesAreNamedAndCleanRemovesThem) {
    const std::string gone = std::to_string(pid_of_a_gone_process());
    const std::string stale = ".x.png.tmp" + gone + "-0.png", stale_obj = ".m.obj.tmp" + gone + "-3.obj";
    const std::string live = ".x.png.tmp" + std::to_string(::getpid()) + "-0.png";  // this test is alive
    for (const std::string& name : {stale, stale_obj, live}) write_text(dir / name, "half");
    const std::string warning = ": warning: a temporary left by an interrupted write (process " + gone +
                                " is gone); --clean removes it [stale-temporary]\n";

    const RunResult warned = mmm(render_args("x.png", "16x16"));
    EXPECT_EQ(warned.exit_code, 0);
    EXPECT_EQ(warned.err, stale_obj + warning + stale + warning);  // sorted by name
    EXPECT_EQ(mmm(morph_args("m.obj")).err, stale_obj + warning + stale + warning);  // any command that writes here

    std::vector<std::string> args = render_args("x.png", "16x16");
    args.erase(std::find(args.begin(), args.end(), "-q"));
    args.push_back("--clean");
    const RunResult cleaned = mmm(args);
    EXPECT_EQ(cleaned.exit_code, 0);
    EXPECT_EQ(cleaned.err, "");
    EXPECT_EQ(cleaned.out, "removed the stale temporary " + stale_obj + "\nremoved the stale temporary " + stale +
                               "\nwrote x.png (16x16)\n");
    EXPECT_EQ(list_dir(dir.path()), assets_and({live, "m.obj", "x.png"}));
    EXPECT_EQ(mmm(render_args("x.png", "16x16")).err, "");  // nothing left to say
}

TEST_F(OutputSafety, AFailedSequenceRemovesNoStaleFrame) {
    ASSERT_EQ(mmm({"sequence", "cube.obj", "twisted.obj", "--size", "16x16", "-q", "-o", "seq", "--frames", "4"}).exit_code, 0);
    fs::remove(dir / "seq/frame_0001.png");
    fs::create_directory(dir / "seq/frame_0001.png");  // frame 1 cannot be written
    const RunResult r = mmm({"sequence", "cube.obj", "twisted.obj", "--size", "16x16", "-q", "-o", "seq", "--frames", "2", "--clean"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "seq/frame_0001.png: error: is a directory [output-unwritable]\n");
    EXPECT_EQ(list_dir(dir / "seq"),
              (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}));
}

}  // namespace
}  // namespace mmm::test
