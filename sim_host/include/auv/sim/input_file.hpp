// SPDX-License-Identifier: Apache-2.0
// Reading the host programs' input files (scenarios, candump logs) without hanging or
// misreading: only a regular file is input. A directory, a device (/dev/zero), a FIFO or a socket
// is an error, so is a file over the caller's size cap; a log is read line by line with a
// line-length cap. Every error is one line naming the path.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace auv::sim {

/// Opens path and checks that it is a regular file of at most max_bytes (what names it in the
/// error, e.g. "scenario file"). Returns the open file (caller closes) or nullptr with error
/// set. Opened non-blocking, so that a FIFO without a writer does not block the open.
std::FILE* openInputFile(const std::string& path, long max_bytes, const char* what, std::string& error);

/// The whole file as text (openInputFile's checks, then one bounded read).
bool readInputFile(const std::string& path, long max_bytes, const char* what, std::string& text,
                   std::string& error);

/// Line by line, each line at most max_line bytes (without its newline).
class LineReader {
 public:
  LineReader(std::FILE* f, std::size_t max_line) : f_(f), max_line_(max_line) {}
  ~LineReader() {
    if (f_ != nullptr) (void)std::fclose(f_);
  }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  enum class Result { kLine, kEnd, kTooLong, kReadError };
  /// The next line into line (without '\n'); kTooLong if it exceeds the cap (reading stops).
  Result next(std::string& line);

 private:
  std::FILE* f_;
  std::size_t max_line_;
};

}  // namespace auv::sim
