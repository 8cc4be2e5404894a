#include "cli/visible_stderr.h"

#include <iostream>
#include <streambuf>
#include <string>

#include "boomerang/core/visible_text.h"

namespace boomerang::cli {
namespace {

// Collects what is written and passes it on, shown visible, at each newline and flush (std::cerr
// flushes after every output operation); a trailing 0xC2 waits for the next byte, so that a
// UTF-8 C1 control split between two writes is still seen whole.
class VisibleTextBuffer : public std::streambuf {
 public:
  explicit VisibleTextBuffer(std::streambuf* target) : target_(target) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    pending_ += traits_type::to_char_type(c);
    if (c == '\n') return sync() == 0 ? c : traits_type::eof();
    return c;
  }
  std::streamsize xsputn(const char* data, std::streamsize size) override {
    pending_.append(data, static_cast<std::size_t>(size));
    return size;
  }
  int sync() override {
    // A lead byte 0xC2 at the end may begin a C1 control whose second byte the next write
    // brings: it waits for it.
    std::string held;
    if (!pending_.empty() && static_cast<unsigned char>(pending_.back()) == 0xC2) {
      held = pending_.back();
      pending_.pop_back();
    }
    if (pending_.empty()) {
      pending_ = held;
      return target_->pubsync();
    }
    const std::string shown = internal::WithControlCharactersShown(pending_);
    pending_ = held;
    const auto size = static_cast<std::streamsize>(shown.size());
    if (target_->sputn(shown.data(), size) != size) return -1;
    return target_->pubsync();
  }

 private:
  std::streambuf* target_;
  std::string pending_;
};

std::streambuf* g_raw_stderr_buffer = nullptr;

}  // namespace

void ShowControlCharactersOnStderr() {
  if (g_raw_stderr_buffer != nullptr) return;
  g_raw_stderr_buffer = std::cerr.rdbuf();
  // Never destroyed: std::cerr may be written to until the very end of the process.
  static auto* const visible = new VisibleTextBuffer(g_raw_stderr_buffer);
  std::cerr.rdbuf(visible);
}

std::ostream& RawStderr() {
  static std::ostream raw(g_raw_stderr_buffer != nullptr ? g_raw_stderr_buffer : std::cerr.rdbuf());
  return raw;
}

}  // namespace boomerang::cli
