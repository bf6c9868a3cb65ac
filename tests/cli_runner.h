#pragma once

// Runs the built burstar tool (BURSTAR_CLI) as a child process, without a shell: in a chosen working directory,
// with stdout and stderr captured, a deadline after which it counts as hung and is killed, and the signal that
// ended it, if any. Shared by the tests that judge the tool from the outside.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace burstar_test
{
    struct CliResult
    {
        int exitCode{-1};    ///< -1 when the tool did not exit by itself
        int signal{0};       ///< the signal that ended it, 0 if none
        bool hung{false};    ///< still running at the deadline (then killed)
        double seconds{0.0};
        std::string out, err;
    };

    inline std::string readWholeFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /// A started tool; wait() collects it. The destructor kills a child still running.
    class CliProcess
    {
    public:
        CliProcess(const std::vector<std::string> &arguments, const std::string &workingDirectory,
                   const std::string &captureStem)
          : outPath_(captureStem + ".out"), errPath_(captureStem + ".err"), started_(std::chrono::steady_clock::now())
        {
            std::vector<std::string> argv = {BURSTAR_CLI};
            argv.insert(argv.end(), arguments.begin(), arguments.end());
            pid_ = ::fork();
            if (pid_ == 0)
            {
                if (!workingDirectory.empty() && ::chdir(workingDirectory.c_str()) != 0)
                    ::_exit(126);
                const int out = ::open(outPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                const int err = ::open(errPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                if (out < 0 || err < 0)
                    ::_exit(126);
                ::dup2(out, STDOUT_FILENO);
                ::dup2(err, STDERR_FILENO);
                std::vector<char *> raw;
                for (std::string &word : argv)
                    raw.push_back(word.data());
                raw.push_back(nullptr);
                ::execv(raw[0], raw.data());
                ::_exit(127);
            }
        }

        ~CliProcess()
        {
            if (pid_ > 0 && !collected_)
            {
                ::kill(pid_, SIGKILL);
                ::waitpid(pid_, nullptr, 0);
            }
        }

        CliProcess(const CliProcess &) = delete;
        CliProcess &operator=(const CliProcess &) = delete;

        pid_t pid() const { return pid_; }

        void sendSignal(int signal) const
        {
            if (pid_ > 0 && !collected_)
                ::kill(pid_, signal);
        }

        /// Waits until the tool ends or the deadline passes (then kills it and reports it hung).
        CliResult wait(double deadlineSeconds)
        {
            CliResult result;
            if (pid_ <= 0)
                return result;
            int status = 0;
            for (;;)
            {
                const pid_t done = ::waitpid(pid_, &status, WNOHANG);
                if (done == pid_)
                    break;
                if (secondsSinceStart() > deadlineSeconds)
                {
                    result.hung = true;
                    ::kill(pid_, SIGKILL);
                    ::waitpid(pid_, &status, 0);
                    break;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
            collected_ = true;
            result.seconds = secondsSinceStart();
            if (!result.hung)
            {
                if (WIFEXITED(status))
                    result.exitCode = WEXITSTATUS(status);
                else if (WIFSIGNALED(status))
                    result.signal = WTERMSIG(status);
            }
            result.out = readWholeFile(outPath_);
            result.err = readWholeFile(errPath_);
            std::remove(outPath_.c_str());
            std::remove(errPath_.c_str());
            return result;
        }

        /// What the tool has written to stderr so far.
        std::string errorsSoFar() const { return readWholeFile(errPath_); }

        double secondsSinceStart() const
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        }

    private:
        std::string outPath_;
        std::string errPath_;
        std::chrono::steady_clock::time_point started_;
        pid_t pid_{-1};
        bool collected_{false};
    };

    inline CliResult runCliIn(const std::string &workingDirectory, const std::vector<std::string> &arguments,
                              double deadlineSeconds = 120.0)
    {
        CliProcess process(arguments, workingDirectory,
                           workingDirectory + "/cli_capture_" + std::to_string(::getpid()));
        return process.wait(deadlineSeconds);
    }

    /// Non-empty lines of a text.
    inline std::vector<std::string> linesOf(const std::string &text)
    {
        std::vector<std::string> lines;
        std::istringstream in(text);
        std::string line;
        while (std::getline(in, line))
            if (line.find_first_not_of(" \t\r") != std::string::npos)
                lines.push_back(line);
        return lines;
    }
}  // namespace burstar_test
