// measure_process RESULT_FILE PROGRAM [ARGS...]: runs PROGRAM (found on
// PATH) with its standard streams, waits for it, and writes one line to
// RESULT_FILE:
//
//   exit=<code> wall=<seconds> user=<seconds> sys=<seconds> maxrss_kb=<KiB>
//
// then exits with PROGRAM's exit code (128 + the signal if it was killed).
// bench/compare runs every case through this. Peak memory must be measured
// from a small parent: Linux counts a child's resident set from the fork on,
// so a child of the Python script would report the script's own memory. This
// program uses only the C library (no iostreams, so libstdc++ is not even
// loaded) and its own resident set is about 1 MB.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
}

double now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fputs("usage: measure_process RESULT_FILE PROGRAM [ARGS...]\n", stderr);
    return 2;
  }
  const double start = now();
  const pid_t child = fork();
  if (child < 0) {
    std::fprintf(stderr, "measure_process: fork: %s\n", std::strerror(errno));
    return 2;
  }
  if (child == 0) {
    execvp(argv[2], argv + 2);
    std::fprintf(stderr, "measure_process: %s: %s\n", argv[2], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (wait4(child, &status, 0, &usage) < 0) {
    if (errno != EINTR) {
      std::fprintf(stderr, "measure_process: wait4: %s\n", std::strerror(errno));
      return 2;
    }
  }
  const double wall = now() - start;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::FILE* result = std::fopen(argv[1], "w");
  if (result == nullptr) {
    std::fprintf(stderr, "measure_process: %s: %s\n", argv[1], std::strerror(errno));
    return 2;
  }
  std::fprintf(result, "exit=%d wall=%.6f user=%.6f sys=%.6f maxrss_kb=%ld\n", code, wall,
               seconds(usage.ru_utime), seconds(usage.ru_stime), usage.ru_maxrss);
  std::fclose(result);
  return code;
}
