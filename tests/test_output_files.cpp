// Output files (scriptmotion(1) "OUTPUT FILES"): -o into a FIFO, a device, symbolic links, a long
// name, a file being read; signals during a write; standard output that cannot be written or is
// a closed pipe; an unreadable --times file. Each test checks what its folder holds afterwards:
// no temporary file left behind, no target replaced or changed when it should not be.
// The tool runs as a child process (fork, exec) so that the test controls its standard streams,
// signals and limits, and sees a death by signal as such.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <thread>

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

using namespace scriptmotion::test;
namespace fs = std::filesystem;
using Args = std::vector<std::string>;

namespace {

const int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};

std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
}

Args operator+(Args a, const Args& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::string link_text(const fs::path& link) { return fs::read_symlink(link).string(); }

mode_t permissions_of(const fs::path& path) {
    struct stat info {};
    REQUIRE(::stat(path.c_str(), &info) == 0);
    return info.st_mode & 07777;
}

// How the tool is started: its working folder, standard streams and what it inherits.
struct Launch {
    fs::path directory;                 ///< empty: the test's working folder
    int input_fd = -1;                  ///< standard input; -1: an empty file
    int output_fd = -1;                 ///< standard output; -1: captured
    bool without_o_tmpfile = false;     ///< preload tests/no_o_tmpfile.cpp
    std::vector<int> ignored_signals;   ///< SIG_IGN when the tool starts, as nohup or a shell's & would
    std::optional<rlim_t> file_size_limit;
    std::optional<mode_t> umask;
    std::optional<uid_t> user;          ///< run as this user (and group of the same number); root only
    fs::path program;                   ///< the tool to run; empty: SCRIPTMOTION_CLI
};

// One run of the tool; its standard output and error are captured in a scratch folder of its own.
class Tool {
public:
    explicit Tool(const Args& args, const Launch& launch = {})
        : capture_("output-files-capture-" + std::to_string(counter_++)) {
        write_file(capture_ / "in", "");
        std::vector<std::string> strings = {launch.program.empty() ? std::string(SCRIPTMOTION_CLI) : launch.program.string()};
        strings.insert(strings.end(), args.begin(), args.end());
        std::vector<std::string> environment;
        for (char** e = environ; *e; ++e) {
            const std::string entry = *e;
            if (launch.without_o_tmpfile && (entry.rfind("LD_PRELOAD=", 0) == 0 || entry.rfind("ASAN_OPTIONS=", 0) == 0)) continue;
            environment.push_back(entry);
        }
        if (launch.without_o_tmpfile) {
            environment.push_back(std::string("LD_PRELOAD=") + SCRIPTMOTION_NO_O_TMPFILE);
            // Under AddressSanitizer the preloaded library comes before its runtime: allowed here.
            const char* asan = std::getenv("ASAN_OPTIONS");
            environment.push_back(std::string("ASAN_OPTIONS=") + (asan ? std::string(asan) + ":" : "") + "verify_asan_link_order=0");
        }
        std::vector<char*> argv, envp;
        for (auto& s : strings) argv.push_back(s.data());
        argv.push_back(nullptr);
        for (auto& s : environment) envp.push_back(s.data());
        envp.push_back(nullptr);
        const std::string in = (capture_ / "in").string(), out = (capture_ / "out").string(), err = (capture_ / "err").string();
        const std::string directory = launch.directory.string();

        pid_ = ::fork();
        REQUIRE(pid_ >= 0);
        if (pid_ == 0) {
            if (!directory.empty() && ::chdir(directory.c_str()) != 0) ::_exit(126);
            const int input = launch.input_fd >= 0 ? launch.input_fd : ::open(in.c_str(), O_RDONLY);
            const int output = launch.output_fd >= 0 ? launch.output_fd : ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            const int error = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            if (input < 0 || output < 0 || error < 0) ::_exit(126);
            ::dup2(input, 0);
            ::dup2(output, 1);
            ::dup2(error, 2);
            for (const int number : kCleanupSignals) ::signal(number, SIG_DFL);
            for (const int number : launch.ignored_signals) ::signal(number, SIG_IGN);
            sigset_t none;
            sigemptyset(&none);
            ::sigprocmask(SIG_SETMASK, &none, nullptr);
            const rlimit no_core{0, 0};
            ::setrlimit(RLIMIT_CORE, &no_core);  // SIGXFSZ would dump core into the working folder
            if (launch.file_size_limit) {
                const rlimit size{*launch.file_size_limit, *launch.file_size_limit};
                ::setrlimit(RLIMIT_FSIZE, &size);
            }
            if (launch.umask) ::umask(*launch.umask);
            if (launch.user && (::setgroups(0, nullptr) != 0 || ::setgid(*launch.user) != 0 || ::setuid(*launch.user) != 0)) ::_exit(126);
            ::execve(argv[0], argv.data(), envp.data());
            ::_exit(127);
        }
    }
    ~Tool() {
        if (!raw_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    Tool(const Tool&) = delete;
    Tool& operator=(const Tool&) = delete;

    pid_t pid() const { return pid_; }
    /// The exit status as a shell gives it, 128 + N after signal N; waits at most 60 s.
    int wait() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!raw_) {
            int raw = 0;
            if (::waitpid(pid_, &raw, WNOHANG) == pid_) {
                raw_ = raw;
            } else if (std::chrono::steady_clock::now() > deadline) {
                FAIL_CHECK("the tool did not end within 60 s");
                ::kill(pid_, SIGKILL);
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            }
        }
        return WIFSIGNALED(*raw_) ? 128 + WTERMSIG(*raw_) : WEXITSTATUS(*raw_);
    }
    /// The signal that ended the tool, 0 if it exited.
    int signal() {
        wait();
        return WIFSIGNALED(*raw_) ? WTERMSIG(*raw_) : 0;
    }
    /// Whether the tool still runs, without reaping it.
    bool running() const {
        if (raw_) return false;
        siginfo_t info{};
        return ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
    }
    std::string out() const { return read_file(capture_ / "out"); }
    std::string err() const { return read_file(capture_ / "err"); }

private:
    static inline int counter_ = 0;
    ScratchDir capture_;
    pid_t pid_ = -1;
    std::optional<int> raw_;
};

// Waits until the tool has a file open in `folder` with something written in it (/proc/PID/fd),
// that is until it is in the middle of its write. False if it ended first or 30 s passed.
bool wait_until_writing(Tool& tool, const fs::path& folder) {
    const std::string prefix = fs::canonical(folder).string() + "/";
    const fs::path descriptors = "/proc/" + std::to_string(tool.pid()) + "/fd";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (tool.running() && std::chrono::steady_clock::now() < deadline) {
        std::error_code error;
        for (fs::directory_iterator it(descriptors, error), end; !error && it != end; it.increment(error)) {
            std::error_code ignored;
            const std::string target = fs::read_symlink(it->path(), ignored).string();
            struct stat info {};
            if (target.rfind(prefix, 0) == 0 && ::stat(it->path().c_str(), &info) == 0 && info.st_size > 0) return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

// A folder with spec.yaml, and what `eval spec.yaml ARGS` writes to standard output.
struct SpecFolder {
    explicit SpecFolder(const std::string& name) : dir(name) { write_file(dir / "spec.yaml", kConstantSpeedSpec); }
    std::string spec() const { return (dir / "spec.yaml").string(); }
    std::string output_of(const Args& args) const {
        Tool tool(args);
        REQUIRE(tool.wait() == 0);
        return tool.out();
    }
    ScratchDir dir;
};

const Args kSamples = {"--samples", "50"};
const Args kLongWrite = {"--dt", "1e-7", "--columns", "t"};  // 2e7 rows: seconds of writing

// A FIFO's reader on a thread: reads at most `limit` bytes, then closes its end. Opened without
// blocking, so that it never waits for a writer that does not come; Linux reports the end
// (POLLHUP) only once a writer has come and gone. Gives up after 30 s.
class FifoReader {
public:
    explicit FifoReader(const fs::path& fifo, std::size_t limit = std::string::npos)
        : fd_(::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)), thread_([this, limit] { read(limit); }) {}
    ~FifoReader() {
        if (thread_.joinable()) thread_.join();
    }
    FifoReader(const FifoReader&) = delete;
    FifoReader& operator=(const FifoReader&) = delete;

    std::string join() {
        thread_.join();
        return received_;
    }

private:
    void read(std::size_t limit) {
        if (fd_ < 0) return;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (received_.size() < limit && std::chrono::steady_clock::now() < deadline) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 100) <= 0) continue;
            char chunk[4096];
            const ssize_t n = ::read(fd_, chunk, std::min(sizeof chunk, limit - received_.size()));
            if (n > 0) received_.append(chunk, static_cast<std::size_t>(n));
            if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) break;  // the writer is done
        }
        ::close(fd_);
    }

    int fd_;
    std::string received_;
    std::thread thread_;
};

}  // namespace

TEST_CASE("output files: a FIFO gets the output in place and stays a FIFO") {
    const SpecFolder folder("output-fifo");
    const fs::path fifo = folder.dir / "fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    for (const Args& command : {Args{"eval", folder.spec()} + kSamples, Args{"plot", folder.spec()}}) {
        CAPTURE(command[0]);
        const std::string expected = folder.output_of(command);
        FifoReader reader(fifo);
        Tool tool(command + Args{"-o", fifo.string()});
        CHECK(tool.wait() == 0);
        CHECK(tool.err().empty());
        CHECK(reader.join() == expected);
        CHECK(fs::is_fifo(fifo));
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "fifo"});
    }
}

TEST_CASE("output files: a FIFO whose reader goes away ends the tool quietly, status 141") {
    const SpecFolder folder("output-fifo-closed");
    const fs::path fifo = folder.dir / "fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    for (const bool ignored : {false, true}) {
        CAPTURE(ignored);
        FifoReader reader(fifo, 1);  // 1 byte, then its end is closed
        Launch launch;
        if (ignored) launch.ignored_signals = {SIGPIPE};
        Tool tool(Args{"eval", folder.spec(), "--dt", "1e-4", "-o", fifo.string()}, launch);  // MBs: more than a pipe holds
        CHECK(tool.wait() == 128 + SIGPIPE);
        CHECK(tool.signal() == SIGPIPE);
        CHECK(tool.err().empty());
        CHECK(reader.join().size() == 1);
        CHECK(fs::is_fifo(fifo));
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "fifo"});
    }
}

TEST_CASE("output files: a device node is written in place, a full one is exit 3 (root only)") {
    const SpecFolder folder("output-device");
    const fs::path null = folder.dir / "null", full = folder.dir / "full";
    if (::geteuid() != 0 || ::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
        ::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
        MESSAGE("no device node test: it needs root and mknod");
        return;
    }
    fs::create_symlink("null", folder.dir / "to-null");
    const auto is_device = [](const fs::path& path, unsigned major_number, unsigned minor_number) {
        struct stat info {};
        return ::lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode) && major(info.st_rdev) == major_number &&
               minor(info.st_rdev) == minor_number;
    };
    for (const Args& command : {Args{"eval", folder.spec()} + kSamples, Args{"plot", folder.spec()}}) {
        CAPTURE(command[0]);
        for (const fs::path& target : {null, folder.dir / "to-null"}) {
            Tool tool(command + Args{"-o", target.string()});
            CHECK(tool.wait() == 0);
            CHECK(tool.err().empty());
        }
        Tool to_full(command + Args{"-o", full.string()});
        CHECK(to_full.wait() == 3);
        CHECK(to_full.err() == "scriptmotion: error: " + full.string() + ": cannot write: No space left on device\n");
        CHECK(is_device(null, 1, 3));
        CHECK(is_device(full, 1, 7));
        CHECK(link_text(folder.dir / "to-null") == "null");
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "null", "full", "to-null"});
    }
}

TEST_CASE("output files: a symbolic link stays, the file at the end of its chain gets the output") {
    const SpecFolder folder("output-links");
    const fs::path& dir = folder.dir.path;
    fs::create_directory(dir / "sub");
    const fs::path target = dir / "out.csv";
    fs::create_symlink("out.csv", dir / "relative");            // relative, in the same folder
    fs::create_symlink("../relative", dir / "sub" / "chained");  // relative to its own folder, to another link
    fs::create_symlink(target, dir / "absolute");
    const std::set<std::string> names = {"spec.yaml", "sub", "out.csv", "relative", "absolute"};
    for (const bool without_o_tmpfile : {false, true}) {
        CAPTURE(without_o_tmpfile);
        int samples = without_o_tmpfile ? 10 : 20;
        for (const fs::path& link : {dir / "relative", dir / "sub" / "chained", dir / "absolute"}) {
            CAPTURE(link);
            write_file(target, "old\n");
            fs::permissions(target, fs::perms(0640));
            const Args sampling = {"--samples", std::to_string(++samples)};
            Launch launch;
            launch.without_o_tmpfile = without_o_tmpfile;
            Tool tool(Args{"eval", folder.spec()} + sampling + Args{"-o", link.string()}, launch);
            CHECK(tool.wait() == 0);
            CHECK(tool.err().empty());
            CHECK(read_file(target) == folder.output_of(Args{"eval", folder.spec()} + sampling));
            CHECK(permissions_of(target) == 0640);
            CHECK(fs::is_symlink(link));
            CHECK(names_in(dir) == names);
            CHECK(names_in(dir / "sub") == std::set<std::string>{"chained"});
        }
    }
    CHECK(link_text(dir / "relative") == "out.csv");
    CHECK(link_text(dir / "sub" / "chained") == "../relative");
    CHECK(link_text(dir / "absolute") == target.string());
}

TEST_CASE("output files: -o naming standard output itself writes to standard output") {
    const SpecFolder folder("output-stdout-itself");
    const fs::path out = folder.dir / "out.csv";
    const Args eval = Args{"eval", folder.spec()} + kSamples;
    const std::string expected = folder.output_of(eval);
    // /proc/self/fd/1 (what /dev/stdout links to), and FILE > FILE; appending stays appending.
    for (const std::string& target : {std::string("/proc/self/fd/1"), out.string()}) {
        CAPTURE(target);
        write_file(out, "before\n");
        Launch launch;
        launch.output_fd = ::open(out.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
        REQUIRE(launch.output_fd >= 0);
        Tool tool(eval + Args{"-o", target}, launch);
        CHECK(tool.wait() == 0);
        ::close(launch.output_fd);
        CHECK(tool.err().empty());
        CHECK(read_file(out) == "before\n" + expected);
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "out.csv"});
    }
    // Standard output a closed pipe: the same quiet end as without -o.
    int ends[2];
    REQUIRE(::pipe2(ends, O_CLOEXEC) == 0);
    ::close(ends[0]);
    Launch launch;
    launch.output_fd = ends[1];
    Tool tool(eval + Args{"-o", "/proc/self/fd/1"}, launch);
    CHECK(tool.wait() == 128 + SIGPIPE);
    ::close(ends[1]);
    CHECK(tool.err().empty());
}

TEST_CASE("output files: a dangling link's target is created, as a shell's > does") {
    const SpecFolder folder("output-dangling");
    const fs::path& dir = folder.dir.path;
    fs::create_symlink("new.csv", dir / "dangling");
    fs::create_symlink("missing/new.csv", dir / "nowhere");
    Launch launch;
    launch.umask = 027;
    Tool tool(Args{"eval", folder.spec()} + kSamples + Args{"-o", (dir / "dangling").string()}, launch);
    CHECK(tool.wait() == 0);
    CHECK(read_file(dir / "new.csv") == folder.output_of(Args{"eval", folder.spec()} + kSamples));
    CHECK(permissions_of(dir / "new.csv") == 0640);  // 0666 less the umask, as any new file
    CHECK(link_text(dir / "dangling") == "new.csv");
    // The target's folder is not created: an I/O failure that creates nothing.
    Tool nowhere(Args{"eval", folder.spec()} + kSamples + Args{"-o", (dir / "nowhere").string()});
    CHECK(nowhere.wait() == 3);
    CHECK(nowhere.err() == "scriptmotion: error: " + (dir / "nowhere").string() + ": cannot write: No such file or directory\n");
    CHECK(link_text(dir / "nowhere") == "missing/new.csv");
    CHECK(names_in(dir) == std::set<std::string>{"spec.yaml", "dangling", "nowhere", "new.csv"});
}

TEST_CASE("output files: -o naming the spec or the --times file is refused, exit 2, nothing written") {
    const SpecFolder folder("output-inputs");
    const fs::path& dir = folder.dir.path;
    write_file(dir / "times.txt", "0\n1\n");
    fs::create_hard_link(dir / "spec.yaml", dir / "hard.yaml");
    fs::create_hard_link(dir / "times.txt", dir / "hard.txt");
    fs::create_symlink("spec.yaml", dir / "soft.yaml");
    const std::set<std::string> names = {"spec.yaml", "times.txt", "hard.yaml", "hard.txt", "soft.yaml"};
    struct Case {
        Args args;
        std::string message;
        bool spec_on_input = false;
    };
    const std::string spec_message = " is the spec being read (spec.yaml)\n";
    const std::vector<Case> cases = {
        {{"eval", "spec.yaml", "--samples", "3", "-o", "./spec.yaml"}, "-o ./spec.yaml" + spec_message},
        {{"eval", "spec.yaml", "--samples", "3", "-o", "hard.yaml"}, "-o hard.yaml" + spec_message},
        {{"eval", "spec.yaml", "--samples", "3", "-o", "soft.yaml"}, "-o soft.yaml" + spec_message},
        {{"eval", "spec.yaml", "--samples", "3", "-o", (dir / "spec.yaml").string()}, "-o " + (dir / "spec.yaml").string() + spec_message},
        {{"plot", "spec.yaml", "-o", "./hard.yaml"}, "-o ./hard.yaml" + spec_message},
        {{"eval", "spec.yaml", "--times", "times.txt", "-o", "./times.txt"}, "-o ./times.txt is the --times file being read (times.txt)\n"},
        {{"eval", "spec.yaml", "--times", "times.txt", "-o", "hard.txt"}, "-o hard.txt is the --times file being read (times.txt)\n"},
        {{"eval", "-", "--samples", "3", "-o", "hard.yaml"}, "-o hard.yaml is the spec being read (standard input)\n", true},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        Launch launch;
        launch.directory = dir;
        const int spec_fd = ::open((dir / "spec.yaml").c_str(), O_RDONLY | O_CLOEXEC);
        REQUIRE(spec_fd >= 0);
        if (c.spec_on_input) launch.input_fd = spec_fd;
        Tool tool(c.args, launch);
        CHECK(tool.wait() == 2);
        ::close(spec_fd);
        CHECK(tool.err() == "scriptmotion: error: " + c.message);
        CHECK(tool.out().empty());
        CHECK(read_file(dir / "spec.yaml") == kConstantSpeedSpec);
        CHECK(read_file(dir / "times.txt") == "0\n1\n");
        CHECK(names_in(dir) == names);
    }
}

TEST_CASE("output files: a name of 250 or 255 characters works, new or replaced") {
    const SpecFolder folder("output-long-name");
    for (const std::size_t length : {250u, 255u}) {
        const std::string name = std::string(length - 4, 'n') + ".csv";
        for (const bool without_o_tmpfile : {false, true}) {
            CAPTURE(length);
            CAPTURE(without_o_tmpfile);
            Launch launch;
            launch.without_o_tmpfile = without_o_tmpfile;
            for (const std::string samples : {"3", "4"}) {  // new, then replaced
                const Args sampling = {"--samples", samples};
                Tool tool(Args{"eval", folder.spec()} + sampling + Args{"-o", (folder.dir / name).string()}, launch);
                CHECK(tool.wait() == 0);
                CHECK(tool.err().empty());
                CHECK(read_file(folder.dir / name) == folder.output_of(Args{"eval", folder.spec()} + sampling));
                CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", name});
            }
            fs::remove(folder.dir / name);
        }
    }
}

TEST_CASE("output files: a replaced file keeps its permission bits and owner, a new one gets 0666 less the umask") {
    const SpecFolder folder("output-mode");
    const fs::path out = folder.dir / "out.csv";
    for (const bool without_o_tmpfile : {false, true}) {
        for (const mode_t mode : {0640, 0604, 0600, 0755}) {
            CAPTURE(without_o_tmpfile);
            CAPTURE(mode);
            write_file(out, "old\n");
            REQUIRE(::chmod(out.c_str(), mode) == 0);
            Launch launch;
            launch.without_o_tmpfile = without_o_tmpfile;
            launch.umask = 077;  // not applied to a replaced file
            Tool tool(Args{"eval", folder.spec()} + kSamples + Args{"-o", out.string()}, launch);
            CHECK(tool.wait() == 0);
            CHECK(read_file(out) == folder.output_of(Args{"eval", folder.spec()} + kSamples));
            CHECK(permissions_of(out) == mode);
        }
        if (::geteuid() == 0) {  // root replacing another user's file: the owner stays
            REQUIRE(::chown(out.c_str(), 65534, 65534) == 0);
            Tool tool(Args{"eval", folder.spec()} + kSamples + Args{"-o", out.string()});
            CHECK(tool.wait() == 0);
            struct stat info {};
            REQUIRE(::stat(out.c_str(), &info) == 0);
            CHECK(info.st_uid == 65534);
            CHECK(info.st_gid == 65534);
        }
        for (const mode_t mask : {022, 077, 002}) {
            CAPTURE(mask);
            fs::remove(out);
            Launch launch;
            launch.without_o_tmpfile = without_o_tmpfile;
            launch.umask = mask;
            Tool tool(Args{"plot", folder.spec(), "-o", out.string()}, launch);
            CHECK(tool.wait() == 0);
            CHECK(permissions_of(out) == (0666 & ~mask));
        }
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "out.csv"});
    }
}

namespace {

// A target with old contents in a folder of its own (out/), which must hold only the target.
struct OldTarget {
    explicit OldTarget(const std::string& name) : folder(name), dir(folder.dir / "out"), path(dir / "target.csv") {
        fs::create_directory(dir);
        write_file(path, old);
        REQUIRE(::chmod(path.c_str(), 0640) == 0);
    }
    void check_unchanged() const {
        CHECK(names_in(dir) == std::set<std::string>{"target.csv"});
        CHECK(read_file(path) == old);
        CHECK(permissions_of(path) == 0640);
    }
    Args eval(const Args& options) const { return Args{"eval", folder.spec()} + options + Args{"-o", path.string()}; }

    SpecFolder folder;
    fs::path dir, path;
    std::string old = "the old contents\n";
};

// Whether `user` may access `path` as `mode` asks (access(2)), the folders above it included:
// asked by a child that has become that user.
bool user_may(uid_t user, const fs::path& path, int mode) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        if (::setgroups(0, nullptr) != 0 || ::setgid(user) != 0 || ::setuid(user) != 0) ::_exit(2);
        ::_exit(::access(path.c_str(), mode) == 0 ? 0 : 1);
    }
    int raw = 0;
    REQUIRE(::waitpid(pid, &raw, 0) == pid);
    return WIFEXITED(raw) && WEXITSTATUS(raw) == 0;
}

}  // namespace

TEST_CASE("output files: a file that may not be written is not replaced, as with a shell's >") {
    const SpecFolder folder("output-read-only");
    const fs::path out = folder.dir / "out.csv";
    Launch launch;
    // Root may write anything: the tool runs as nobody, in a folder nobody may write. The build's
    // tool may lie in a folder nobody cannot enter (a clone in a 0700 folder): nobody runs a copy
    // in the scratch folder (the library is linked in statically; the rest is in system folders).
    const ScratchDir tool_copy("output-read-only-tool");
    if (::geteuid() == 0) {
        launch.user = 65534;
        launch.program = tool_copy / "scriptmotion";
        fs::copy_file(SCRIPTMOTION_CLI, launch.program);
        REQUIRE(::chmod(tool_copy.path.c_str(), 0755) == 0);
        REQUIRE(::chmod(launch.program.c_str(), 0755) == 0);
        REQUIRE(::chmod(folder.dir.path.c_str(), 0777) == 0);
        REQUIRE(::chmod(folder.spec().c_str(), 0644) == 0);
        if (!user_may(*launch.user, launch.program, X_OK) || !user_may(*launch.user, folder.spec(), R_OK) ||
            !user_may(*launch.user, folder.dir.path, W_OK | X_OK)) {
            MESSAGE("skipped: run as root, the case runs the tool as nobody (uid 65534), who cannot reach the "
                    "temporary folder " << fs::temp_directory_path() << "; set TMPDIR to a folder every user may enter");
            return;
        }
    }
    for (const mode_t mode : {0444, 0644}) {
        CAPTURE(mode);
        write_file(out, "old\n");
        if (launch.user) REQUIRE(::chown(out.c_str(), *launch.user, *launch.user) == 0);
        REQUIRE(::chmod(out.c_str(), mode) == 0);
        Tool tool(Args{"eval", folder.spec()} + kSamples + Args{"-o", out.string()}, launch);
        if (mode == 0444) {
            CHECK(tool.wait() == 3);
            CHECK(tool.err() == "scriptmotion: error: " + out.string() + ": cannot write: Permission denied\n");
            CHECK(read_file(out) == "old\n");
        } else {
            CHECK(tool.wait() == 0);
            CHECK(read_file(out) == folder.output_of(Args{"eval", folder.spec()} + kSamples));
        }
        CHECK(permissions_of(out) == mode);
        CHECK(names_in(folder.dir.path) == std::set<std::string>{"spec.yaml", "out.csv"});
    }
}

TEST_CASE("output files: a signal during a write removes the temporary file, the old file stays, 128 + N") {
    const OldTarget target("output-signals");
    for (const bool without_o_tmpfile : {false, true}) {
        for (const int number : kCleanupSignals) {
            CAPTURE(without_o_tmpfile);
            CAPTURE(number);
            Launch launch;
            launch.without_o_tmpfile = without_o_tmpfile;
            Tool tool(target.eval(kLongWrite), launch);
            REQUIRE_MESSAGE(wait_until_writing(tool, target.dir), "the tool did not start writing: ", tool.err());
            // O_TMPFILE: no name in the folder while it writes; without it a .scriptmotion-XXXXXX.
            const auto writing = names_in(target.dir);
            if (without_o_tmpfile) {
                CHECK(writing.size() == 2);
                CHECK(writing.begin()->rfind(".scriptmotion-", 0) == 0);
                CHECK(writing.begin()->size() == 20);
            } else {
                CHECK(writing == std::set<std::string>{"target.csv"});
            }
            REQUIRE(::kill(tool.pid(), number) == 0);
            CHECK(tool.wait() == 128 + number);
            CHECK(tool.signal() == number);
            CHECK(tool.err().empty());
            target.check_unchanged();
        }
    }
}

TEST_CASE("output files: with O_TMPFILE even SIGKILL during a write leaves nothing behind") {
    const OldTarget target("output-sigkill");
    Tool tool(target.eval(kLongWrite));
    REQUIRE(wait_until_writing(tool, target.dir));
    REQUIRE(::kill(tool.pid(), SIGKILL) == 0);
    CHECK(tool.wait() == 128 + SIGKILL);
    target.check_unchanged();
}

TEST_CASE("output files: a file size limit reached is SIGXFSZ (153), or exit 3 when SIGXFSZ is ignored") {
    const OldTarget target("output-file-size");
    for (const bool without_o_tmpfile : {false, true}) {
        CAPTURE(without_o_tmpfile);
        Launch launch;
        launch.without_o_tmpfile = without_o_tmpfile;
        launch.file_size_limit = 100000;  // the output is MBs
        Tool limited(target.eval({"--dt", "1e-4"}), launch);
        CHECK(limited.wait() == 128 + SIGXFSZ);
        CHECK(limited.err().empty());
        target.check_unchanged();
        launch.ignored_signals = {SIGXFSZ};
        Tool ignoring(target.eval({"--dt", "1e-4"}), launch);
        CHECK(ignoring.wait() == 3);
        CHECK(ignoring.err() == "scriptmotion: error: " + target.path.string() + ": cannot write: File too large\n");
        target.check_unchanged();
    }
}

TEST_CASE("output files: a signal ignored when the tool starts (nohup) stays ignored") {
    const OldTarget target("output-nohup");
    const Args options = {"--dt", "1e-6", "--columns", "t"};
    Launch launch;
    launch.ignored_signals = {SIGHUP};
    Tool tool(target.eval(options), launch);
    wait_until_writing(tool, target.dir);
    ::kill(tool.pid(), SIGHUP);
    CHECK(tool.wait() == 0);
    CHECK(read_file(target.path) == target.folder.output_of(Args{"eval", target.folder.spec()} + options));
    CHECK(names_in(target.dir) == std::set<std::string>{"target.csv"});
}

namespace {

// Each command that writes to standard output, over the files of `folder`.
std::vector<Args> commands_writing_to_standard_output(const SpecFolder& folder) {
    write_file(folder.dir / "times.txt", "0\n1\n");
    const std::string a = (folder.dir / "a.csv").string();
    if (!fs::exists(a)) write_file(a, folder.output_of(Args{"eval", folder.spec()} + kSamples));
    return {
        {"info", folder.spec()},
        {"info", "--json", folder.spec()},
        {"diff", a, a},
        {"plot", folder.spec()},
        Args{"eval", folder.spec()} + kSamples,
        Args{"eval", folder.spec(), "--format", "json"} + kSamples,
        Args{"eval", folder.spec(), "--format", "glb"} + kSamples,
        {"eval", folder.spec(), "--times", (folder.dir / "times.txt").string()},
        {"--help"},
        {"--version"},
        {"eval", "--help"},
    };
}

}  // namespace

TEST_CASE("output files: standard output that cannot be written is exit 3 with the reason, for every command") {
    const SpecFolder folder("output-stdout-full");
    // A full device: a node made here when root, else /dev/full, written into (never replaced).
    std::string full = (folder.dir / "full").string();
    if (::geteuid() != 0 || ::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) full = "/dev/full";
    if (!fs::exists(full)) {
        MESSAGE("no full device: test skipped");
        return;
    }
    const auto commands = commands_writing_to_standard_output(folder);
    const auto names = names_in(folder.dir.path);
    for (const Args& command : commands) {
        CAPTURE(command[0]);
        CAPTURE(command.back());
        Launch launch;
        launch.output_fd = ::open(full.c_str(), O_WRONLY | O_CLOEXEC);
        REQUIRE(launch.output_fd >= 0);
        Tool tool(command, launch);
        CHECK(tool.wait() == 3);
        ::close(launch.output_fd);
        CHECK(tool.err() == "scriptmotion: error: cannot write to standard output: No space left on device\n");
    }
    // The co-process, answering on standard input's times.
    {
        Launch launch;
        launch.output_fd = ::open(full.c_str(), O_WRONLY | O_CLOEXEC);
        launch.input_fd = ::open((folder.dir / "times.txt").c_str(), O_RDONLY | O_CLOEXEC);
        Tool tool(Args{"eval", folder.spec(), "--times", "-"}, launch);
        CHECK(tool.wait() == 3);
        ::close(launch.output_fd);
        ::close(launch.input_fd);
        CHECK(tool.err() == "scriptmotion: error: cannot write to standard output: No space left on device\n");
    }
    // What writes nothing to standard output does not fail: validate, and eval -o.
    for (const Args& command : {Args{"validate", folder.spec()},
                                Args{"eval", folder.spec(), "--samples", "3", "-o", (folder.dir / "b.csv").string()}}) {
        Launch launch;
        launch.output_fd = ::open(full.c_str(), O_WRONLY | O_CLOEXEC);
        Tool tool(command, launch);
        CHECK(tool.wait() == 0);
        ::close(launch.output_fd);
        CHECK(tool.err().empty());
    }
    fs::remove(folder.dir / "b.csv");
    CHECK(names_in(folder.dir.path) == names);
}

TEST_CASE("output files: standard output into a closed pipe ends quietly with status 141, for every command") {
    const SpecFolder folder("output-stdout-pipe");
    const auto commands = commands_writing_to_standard_output(folder);
    const auto names = names_in(folder.dir.path);
    for (const bool ignored : {false, true}) {
        for (Args command : commands) {
            CAPTURE(ignored);
            CAPTURE(command[0]);
            CAPTURE(command.back());
            int ends[2];
            REQUIRE(::pipe2(ends, O_CLOEXEC) == 0);
            ::close(ends[0]);  // nobody reads
            Launch launch;
            launch.output_fd = ends[1];
            if (ignored) launch.ignored_signals = {SIGPIPE};
            Tool tool(command, launch);
            CHECK(tool.wait() == 128 + SIGPIPE);
            CHECK(tool.signal() == SIGPIPE);
            ::close(ends[1]);
            CHECK(tool.err().empty());
        }
        // The co-process too.
        int ends[2];
        REQUIRE(::pipe2(ends, O_CLOEXEC) == 0);
        ::close(ends[0]);
        Launch launch;
        launch.output_fd = ends[1];
        launch.input_fd = ::open((folder.dir / "times.txt").c_str(), O_RDONLY | O_CLOEXEC);
        if (ignored) launch.ignored_signals = {SIGPIPE};
        Tool tool(Args{"eval", folder.spec(), "--times", "-"}, launch);
        CHECK(tool.wait() == 128 + SIGPIPE);
        CHECK(tool.err().empty());
        ::close(ends[1]);
        ::close(launch.input_fd);
    }
    CHECK(names_in(folder.dir.path) == names);
}

TEST_CASE("output files: an unreadable --times file is an error before anything is written") {
    const SpecFolder folder("output-times");
    const fs::path& dir = folder.dir.path;
    fs::create_directory(dir / "folder");
    const fs::path out = dir / "out.csv";
    struct Case {
        std::string times, message;
    };
    for (const Case& c : std::vector<Case>{{(dir / "folder").string(), ": cannot read: is a directory\n"},
                                           {(dir / "none.txt").string(), ": cannot open: No such file or directory\n"}}) {
        CAPTURE(c.times);
        for (const std::string format : {"csv", "json"}) {
            Tool to_stdout(Args{"eval", folder.spec(), "--format", format, "--times", c.times});
            CHECK(to_stdout.wait() == 3);
            CHECK(to_stdout.out().empty());
            CHECK(to_stdout.err() == "scriptmotion: error: " + c.times + c.message);
            Tool to_file(Args{"eval", folder.spec(), "--format", format, "--times", c.times, "-o", out.string()});
            CHECK(to_file.wait() == 3);
            CHECK_FALSE(fs::exists(out));
        }
    }
    // Standard input a folder.
    Launch launch;
    launch.input_fd = ::open((dir / "folder").c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    REQUIRE(launch.input_fd >= 0);
    Tool tool(Args{"eval", folder.spec(), "--times", "-"}, launch);
    CHECK(tool.wait() == 3);
    ::close(launch.input_fd);
    CHECK(tool.out().empty());
    CHECK(tool.err() == "scriptmotion: error: <stdin>: cannot read: is a directory\n");
    CHECK(names_in(dir) == std::set<std::string>{"spec.yaml", "folder"});
}
