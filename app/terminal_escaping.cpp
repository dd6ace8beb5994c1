#include "terminal_escaping.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace gw::app {

namespace {

std::streambuf* g_raw_err = nullptr;

class EscapingBuffer : public std::streambuf {
 public:
  explicit EscapingBuffer(std::streambuf* raw) : raw_(raw) {}
  ~EscapingBuffer() override { flush_pending(); }

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    const char c = traits_type::to_char_type(ch);
    return put(&c, 1) ? ch : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override { return put(s, n) ? n : 0; }
  int sync() override {
    flush_pending();
    return raw_->pubsync();
  }

 private:
  bool raw_put(const char* s, std::streamsize n) { return raw_->sputn(s, n) == n; }
  bool escape(const char* format, unsigned value) {
    char hex[8];
    const int n = std::snprintf(hex, sizeof hex, format, value);
    return raw_put(hex, n);
  }
  void flush_pending() {
    if (pending_c2_) raw_put("\xc2", 1);
    pending_c2_ = false;
  }
  bool put(const char* s, std::streamsize n) {
    std::streamsize run = 0;  // start of the bytes passed through unchanged
    for (std::streamsize i = 0; i < n; ++i) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (pending_c2_) {
        pending_c2_ = false;
        if (c >= 0x80 && c <= 0x9f) {
          if (!escape("\\u%04x", c)) return false;
          run = i + 1;
          continue;
        }
        if (!raw_put("\xc2", 1)) return false;
      }
      const bool control = (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f;
      if (!control && c != 0xc2) continue;
      if (!raw_put(s + run, i - run)) return false;
      run = i + 1;
      if (c == 0xc2) {
        pending_c2_ = true;  // a C1 control or an ordinary Latin-1 letter: the next byte says
      } else if (!escape("\\x%02x", c)) {
        return false;
      }
    }
    return raw_put(s + run, n - run);
  }

  std::streambuf* raw_;
  bool pending_c2_ = false;
};

std::unique_ptr<EscapingBuffer> g_out, g_err, g_log;

}  // namespace

TerminalEscaping::TerminalEscaping()
    : raw_out_(std::cout.rdbuf()), raw_err_(std::cerr.rdbuf()), raw_log_(std::clog.rdbuf()) {
  g_raw_err = raw_err_;
  g_out = std::make_unique<EscapingBuffer>(raw_out_);
  g_err = std::make_unique<EscapingBuffer>(raw_err_);
  g_log = std::make_unique<EscapingBuffer>(raw_log_);
  std::cout.rdbuf(g_out.get());
  std::cerr.rdbuf(g_err.get());
  std::clog.rdbuf(g_log.get());
}

TerminalEscaping::~TerminalEscaping() {
  std::cout.flush();
  std::cerr.flush();
  std::clog.flush();
  std::cout.rdbuf(raw_out_);
  std::cerr.rdbuf(raw_err_);
  std::clog.rdbuf(raw_log_);
  g_out.reset();
  g_err.reset();
  g_log.reset();
  g_raw_err = nullptr;
}

std::ostream& raw_stderr() {
  static std::ostream raw(nullptr);
  raw.rdbuf(g_raw_err ? g_raw_err : std::cerr.rdbuf());
  return raw;
}

}  // namespace gw::app
