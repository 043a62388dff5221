// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace auv::sim {

std::FILE* openInputFile(const std::string& path, long max_bytes, const char* what, std::string& error) {
  // O_NONBLOCK: open() of a FIFO with no writer would otherwise wait forever; the fstat below
  // rejects it anyway. A regular file ignores the flag.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = path + ": cannot read " + what + " (" + std::strerror(errno) + ")";
    return nullptr;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = path + ": " + what + " must be a regular file" +
            (S_ISDIR(st.st_mode) ? std::string(" (it is a directory)") : std::string(""));
    (void)::close(fd);
    return nullptr;
  }
  if (st.st_size > max_bytes) {
    error = path + ": " + what + " is larger than " + std::to_string(max_bytes) + " bytes";
    (void)::close(fd);
    return nullptr;
  }
  const int fl = ::fcntl(fd, F_GETFL);
  if (fl >= 0) (void)::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "r");
  if (f == nullptr) {
    error = path + ": cannot read " + what;
    (void)::close(fd);
  }
  return f;
}

bool readInputFile(const std::string& path, long max_bytes, const char* what, std::string& text,
                   std::string& error) {
  std::FILE* f = openInputFile(path, max_bytes, what, error);
  if (f == nullptr) return false;
  text.clear();
  char buf[4096];
  std::size_t n = 0;
  // The cap is checked again while reading: the file may grow after fstat.
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > static_cast<std::size_t>(max_bytes)) {
      (void)std::fclose(f);
      error = path + ": " + what + " is larger than " + std::to_string(max_bytes) + " bytes";
      return false;
    }
  }
  const bool ok = std::ferror(f) == 0;
  (void)std::fclose(f);
  if (!ok) error = path + ": cannot read " + what;
  return ok;
}

LineReader::Result LineReader::next(std::string& line) {
  line.clear();
  int c = 0;
  while ((c = std::fgetc(f_)) != EOF) {
    if (c == '\n') return Result::kLine;
    if (line.size() >= max_line_) return Result::kTooLong;
    line.push_back(static_cast<char>(c));
  }
  if (std::ferror(f_) != 0) return Result::kReadError;
  return line.empty() ? Result::kEnd : Result::kLine;
}

}  // namespace auv::sim
