// `eval --times -` as a co-process (scriptmotion(1) CO-PROCESS MODE): a real child process, driven through pipes, gets
// one time, answers it, and only then gets the next. Each read has a timeout, so output held
// back until end of input makes the test fail instead of hang.

#include "test_support.hpp"

#include <scriptmotion/compare/output_table.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <optional>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

constexpr int kTimeoutMs = 10000;

// `scriptmotion ARGS` with its standard input, output and error on pipes.
class CoProcess {
public:
    explicit CoProcess(const std::vector<std::string>& args) {
        previous_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);  // a child that died must fail a CHECK, not kill us
        int in[2], out[2], err[2];
        REQUIRE(::pipe(in) == 0);
        REQUIRE(::pipe(out) == 0);
        REQUIRE(::pipe(err) == 0);
        pid_ = ::fork();
        REQUIRE(pid_ >= 0);
        if (pid_ == 0) {
            ::dup2(in[0], 0);
            ::dup2(out[1], 1);
            ::dup2(err[1], 2);
            for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) ::close(fd);
            std::vector<char*> argv;
            std::string program = SCRIPTMOTION_CLI;
            argv.push_back(program.data());
            std::vector<std::string> copy = args;
            for (std::string& a : copy) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(program.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(in[0]);
        ::close(out[1]);
        ::close(err[1]);
        to_child_ = in[1];
        from_child_ = out[0];
        errors_ = err[0];
    }
    ~CoProcess() {
        close_input();
        if (pid_ > 0 && !status_) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        for (int fd : {from_child_, errors_})
            if (fd >= 0) ::close(fd);
        std::signal(SIGPIPE, previous_sigpipe_);
    }
    CoProcess(const CoProcess&) = delete;
    CoProcess& operator=(const CoProcess&) = delete;

    void write(const std::string& text) {
        REQUIRE(to_child_ >= 0);
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t n = ::write(to_child_, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR) continue;
            REQUIRE_MESSAGE(n > 0, "cannot write to the tool: ", std::strerror(errno));
            done += static_cast<std::size_t>(n);
        }
    }
    void close_input() {
        if (to_child_ >= 0) ::close(to_child_);
        to_child_ = -1;
    }
    /// The next line of standard output (without '\n'), or nothing if none comes within the timeout.
    std::optional<std::string> read_line(int timeout_ms = kTimeoutMs) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
        while (true) {
            const auto newline = buffer_.find('\n');
            if (newline != std::string::npos) {
                std::string line = buffer_.substr(0, newline);
                buffer_.erase(0, newline + 1);
                return line;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return std::nullopt;
            pollfd p{from_child_, POLLIN, 0};
            const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
            if (ready < 0 && errno == EINTR) continue;
            if (ready <= 0) return std::nullopt;
            char chunk[4096];
            const ssize_t n = ::read(from_child_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;  // end of output
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }
    /// Whatever standard output still holds after the child ended.
    std::string rest() {
        std::string all = buffer_;
        buffer_.clear();
        char chunk[4096];
        for (ssize_t n; (n = ::read(from_child_, chunk, sizeof chunk)) > 0;) all.append(chunk, static_cast<std::size_t>(n));
        return all;
    }
    /// The exit status, waiting at most the timeout (-1 if the child has not ended by then).
    int wait() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kTimeoutMs);
        while (!status_) {
            int raw = 0;
            const pid_t done = ::waitpid(pid_, &raw, WNOHANG);
            if (done == pid_) {
                status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
                break;
            }
            if (std::chrono::steady_clock::now() > deadline) return -1;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return *status_;
    }
    std::string errors() {
        std::string all;
        char chunk[4096];
        for (ssize_t n; (n = ::read(errors_, chunk, sizeof chunk)) > 0;) all.append(chunk, static_cast<std::size_t>(n));
        return all;
    }

private:
    pid_t pid_ = -1;
    int to_child_ = -1, from_child_ = -1, errors_ = -1;
    std::string buffer_;
    std::optional<int> status_;
    void (*previous_sigpipe_)(int) = SIG_DFL;
};

// spec.yaml in the test's scratch folder.
std::string spec_path(const ScratchDir& scratch) {
    write_file(scratch / "spec.yaml", kConstantSpeedSpec);
    return (scratch / "spec.yaml").string();
}

// The CSV lines (header left out) that `eval --at TIMES` writes, to compare the answers with.
std::vector<std::string> batch_lines(const std::string& spec, const std::string& times) {
    const CommandResult result = run_cli("eval '" + spec + "' --at " + times);
    REQUIRE(result.status == 0);
    std::vector<std::string> lines;
    std::istringstream in(result.out);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

}  // namespace

TEST_CASE("coprocess: each time written to --times - is answered before the next is read") {
    const ScratchDir scratch("coprocess-csv");
    const std::string spec = spec_path(scratch);
    CoProcess tool({"eval", spec, "--times", "-"});
    // The header comes before any time is written.
    const auto header = tool.read_line();
    REQUIRE_MESSAGE(header, "no header within the timeout");
    CHECK(*header == "t,px,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,alphax,alphay,alphaz");
    // Out of order, repeated, with spaces and a CRLF: each answered at once, exactly as --at
    // gives the same times in the same order.
    const std::vector<std::string> times = {"0.5", "1.75", "0.25", "0.25", "2", "0"};
    const std::vector<std::string> batch = batch_lines(spec, "0.5,1.75,0.25,0.25,2,0");
    REQUIRE(batch.size() == times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        CAPTURE(times[k]);
        tool.write(" " + times[k] + (times[k] == "2" ? "\r\n" : "\n"));
        const auto answer = tool.read_line();
        REQUIRE_MESSAGE(answer, "no answer within the timeout: the tool holds its output back");
        CHECK(*answer == batch[k]);
    }
    tool.close_input();
    CHECK(tool.wait() == 0);
    CHECK(tool.rest().empty());
    CHECK(tool.errors().empty());
}

TEST_CASE("coprocess: json lines and json answer line by line too") {
    const ScratchDir scratch("coprocess-json");
    const std::string spec = spec_path(scratch);
    {
        CoProcess tool({"eval", spec, "--times", "-", "--format", "jsonl", "--columns", "t,px,py,pz,speed"});
        for (const std::string t : {"0.5", "1"}) {
            tool.write(t + "\n");
            const auto answer = tool.read_line();
            REQUIRE_MESSAGE(answer, "no answer within the timeout");
            const auto sample = nlohmann::json::parse(*answer);
            CHECK(sample["t"].get<double>() == std::stod(t));
            CHECK(sample["p"].size() == 3);
        }
        tool.close_input();
        CHECK(tool.wait() == 0);
    }
    {
        CoProcess tool({"eval", spec, "--times", "-", "--format", "json"});
        const auto opening = tool.read_line();
        REQUIRE(opening);
        CHECK(*opening == "{\"scriptmotion\":1,\"name\":\"scripted_body\",\"t0\":0,\"t1\":2,\"samples\":[");
        std::string document = *opening + "\n";
        for (const std::string t : {"0.5", "1", "1.5"}) {
            tool.write(t + "\n");
            const auto answer = tool.read_line();
            REQUIRE_MESSAGE(answer, "no answer within the timeout");
            CHECK(answer->rfind(t == "0.5" ? "{\"t\":" + t : ",{\"t\":" + t, 0) == 0);
            document += *answer + "\n";
        }
        tool.close_input();
        CHECK(tool.wait() == 0);
        document += tool.rest();
        const auto parsed = nlohmann::json::parse(document);
        CHECK(parsed["samples"].size() == 3);
        CHECK(parse_output_table(document, "json").rows() == 3);
    }
}

TEST_CASE("coprocess: a bad line stops the tool with its line number and exit status 2") {
    const ScratchDir scratch("coprocess-bad");
    const std::string spec = spec_path(scratch);
    struct Case {
        std::string bad, message;
    };
    for (const Case& c : std::vector<Case>{{"abc", "scriptmotion: error: <stdin>:3:1: 'abc' is not a number\n"},
                                           {"2.5", "scriptmotion: error: <stdin>:3:1: t = 2.5 is outside the motion's time range [0, 2]\n"},
                                           {"nan", "scriptmotion: error: <stdin>:3:1: 'nan' is not a number\n"},
                                           {"1 2", "scriptmotion: error: <stdin>:3:1: '1 2' is not a number\n"}}) {
        CAPTURE(c.bad);
        CoProcess tool({"eval", spec, "--times", "-", "--columns", "t,s"});
        REQUIRE(tool.read_line());  // header
        tool.write("1\n");
        const auto answer = tool.read_line();
        REQUIRE(answer);
        CHECK(answer->rfind("1,", 0) == 0);
        tool.write("\n" + c.bad + "\n");  // a blank line 2 is skipped, but counted
        CHECK(tool.wait() == 2);
        CHECK(tool.rest().empty());
        CHECK(tool.errors() == c.message);
    }
}

TEST_CASE("coprocess: --times FILE names the file in its messages") {
    const ScratchDir scratch("coprocess-file");
    const auto& dir = scratch.path;
    write_file(dir / "spec.yaml", kConstantSpeedSpec);
    write_file(dir / "times.txt", "0\n1\n\n2\n");
    const std::string spec = std::string("'").append((dir / "spec.yaml").string()).append("'");
    const CommandResult good = run_cli("eval " + spec + " --times '" + (dir / "times.txt").string() + "' --columns t");
    CHECK(good.status == 0);
    CHECK(good.out == "t\n0\n1\n2\n");
    write_file(dir / "bad.txt", "0\n1\n1.5x\n");
    const CommandResult bad = run_cli("eval " + spec + " --times '" + (dir / "bad.txt").string() + "' --columns t");
    CHECK(bad.status == 2);
    CHECK(bad.err == "scriptmotion: error: " + (dir / "bad.txt").string() + ":3:1: '1.5x' is not a number\n");
    const CommandResult missing = run_cli("eval " + spec + " --times '" + (dir / "none.txt").string() + "'");
    CHECK(missing.status == 3);
    const CommandResult both = run_cli("eval - --times -", kConstantSpeedSpec);
    CHECK(both.status == 2);
}
