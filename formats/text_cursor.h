// A forward cursor over text mesh files (OBJ, OFF, ascii PLY and STL) that
// parses numbers with std::from_chars and counts lines for error messages.
// It never reads past the end of its text.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace ergc::formats {

//! How reading one number went.
enum class NumberResult {
  kOk,
  kMissing,     //!< the line (or the text) ended before a token
  kInvalid,     //!< the token is not a number of the wanted kind
  kOutOfRange,  //!< a number, but too large for the type
};

class TextCursor {
 public:
  //! `comment` starts a comment that runs to the end of the line ('\0': none).
  explicit TextCursor(std::string_view text, char comment = '\0')
      : text_(text), comment_(comment) {}

  std::size_t line() const { return line_; }
  std::size_t offset() const { return pos_; }
  bool at_end() const { return pos_ >= text_.size(); }
  std::string_view rest() const { return text_.substr(pos_); }
  std::size_t remaining() const { return text_.size() - pos_; }

  //! Skips spaces, tabs, CR, VT, FF and a comment; stops at a newline.
  void skip_blanks() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_blank(c)) {
        ++pos_;
      } else if (c == comment_ && c != '\0') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  //! Skips all whitespace (newlines included) and comments.
  void skip_whitespace() {
    for (;;) {
      skip_blanks();
      if (pos_ < text_.size() && text_[pos_] == '\n') {
        ++pos_;
        ++line_;
      } else {
        return;
      }
    }
  }

  //! True when only blanks or a comment remain on this line.
  bool at_line_end() {
    skip_blanks();
    return pos_ >= text_.size() || text_[pos_] == '\n';
  }

  //! Moves to the start of the next line (or the end).
  void skip_line() {
    const std::size_t newline = text_.find('\n', pos_);
    if (newline == std::string_view::npos) {
      pos_ = text_.size();
    } else {
      pos_ = newline + 1;
      ++line_;
    }
  }

  //! The token that starts here on this line, without consuming it.
  std::string_view peek_token() {
    skip_blanks();
    std::size_t end = pos_;
    while (end < text_.size() && !is_delimiter(text_[end])) ++end;
    return text_.substr(pos_, end - pos_);
  }

  //! The token that starts here on this line; empty at the line's end.
  std::string_view next_token() {
    const std::string_view token = peek_token();
    pos_ += token.size();
    return token;
  }

  //! Reads a decimal floating-point token on this line. A non-finite value
  //! ("nan", "inf") is returned as kOk: callers decide what it means.
  NumberResult read_double(double* value) { return read_number(value); }

  //! Reads a decimal integer token on this line ("1.5" is kInvalid).
  NumberResult read_int(std::int64_t* value) { return read_number(value); }

  //! Reads an integer token, stopping before a '/' (OBJ's "v/vt/vn").
  NumberResult read_int_before_slash(std::int64_t* value) {
    skip_blanks();
    if (pos_ >= text_.size() || text_[pos_] == '\n') return NumberResult::kMissing;
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    if (*begin == '+') ++begin;
    const auto [stop, error] = std::from_chars(begin, end, *value);
    if (error == std::errc::invalid_argument) return NumberResult::kInvalid;
    if (stop < end && !is_delimiter(*stop) && *stop != '/') return NumberResult::kInvalid;
    if (error == std::errc::result_out_of_range) return NumberResult::kOutOfRange;
    pos_ = static_cast<std::size_t>(stop - text_.data());
    return NumberResult::kOk;
  }

  //! The character here, or '\0' at the end.
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void advance(std::size_t n = 1) { pos_ += n; }

  static bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

 private:
  bool is_delimiter(char c) const {
    return is_blank(c) || c == '\n' || (c == comment_ && c != '\0');
  }

  template <typename T>
  NumberResult read_number(T* value) {
    skip_blanks();
    if (pos_ >= text_.size() || text_[pos_] == '\n') return NumberResult::kMissing;
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    // from_chars takes no leading '+', which some writers emit.
    if (*begin == '+' && begin + 1 < end && begin[1] != '-') ++begin;
    const auto [stop, error] = std::from_chars(begin, end, *value);
    if (error == std::errc::invalid_argument) return NumberResult::kInvalid;
    if (stop < end && !is_delimiter(*stop)) return NumberResult::kInvalid;
    if (error == std::errc::result_out_of_range) return NumberResult::kOutOfRange;
    pos_ = static_cast<std::size_t>(stop - text_.data());
    return NumberResult::kOk;
  }

  std::string_view text_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

}  // namespace ergc::formats
