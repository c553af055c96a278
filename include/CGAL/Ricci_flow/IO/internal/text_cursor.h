// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_INTERNAL_TEXT_CURSOR_H
#define CGAL_RICCI_FLOW_IO_INTERNAL_TEXT_CURSOR_H

/// \file IO/internal/text_cursor.h
/// What the format readers (`IO/read_off.h`, `IO/read_obj.h`, `IO/read_ply.h`, `IO/read_stl.h`)
/// share: locale-independent number parsing (`std::from_chars`, with `nan`, `inf` and values out of
/// range), a cursor over text with line counting and comments, the messages of a failure, and the
/// replace-on-success contract of the buffer readers.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>

#include <charconv>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <utility>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// The index stored for a face corner that cannot denote any vertex (negative, zero in OBJ, too
/// large for `std::size_t`); it is out of range for every soup, so the input checks report it.
constexpr std::size_t invalid_soup_index = (std::numeric_limits<std::size_t>::max)();

/// Sets `*detail` to `msg` if `detail` is not null; returns `s`.
inline Status fail(Status s, std::string* detail, const std::string& msg)
{
  if(detail != nullptr)
    *detail = msg;
  return s;
}

/// `"line N: " + msg`.
inline std::string at_line(std::size_t line, const std::string& msg)
{
  return "line " + std::to_string(line) + ": " + msg;
}

/// Case-insensitive comparison of the token `[b, e)` with the lower-case word `w`.
inline bool token_equals(const char* b, const char* e, const char* w)
{
  const std::size_t n = std::strlen(w);
  if(static_cast<std::size_t>(e - b) != n)
    return false;
  for(std::size_t i = 0; i < n; ++i)
  {
    char c = b[i];
    if(c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
    if(c != w[i])
      return false;
  }
  return true;
}

/// The token `[b, e)` as a string, shortened for messages.
inline std::string quote(const char* b, const char* e)
{
  std::string s(b, static_cast<std::size_t>(e - b));
  if(s.size() > 40)
    s = s.substr(0, 40) + "...";
  return "'" + s + "'";
}

// ------------------------------------------------------------------------------------------------
// numbers

/// Value of a decimal floating-point token that `std::from_chars` reports as out of range:
/// +-infinity on overflow, +-0 on underflow.
inline double out_of_range_value(const char* b, const char* e)
{
  bool negative = false;
  if(b != e && (*b == '-' || *b == '+'))
  {
    negative = (*b == '-');
    ++b;
  }
  // decimal exponent of the leading digit of the mantissa
  long long lead = 0;
  bool seen_nonzero = false, after_point = false;
  long long zeros_after_point = 0, digits_before_point = 0;
  for(; b != e && *b != 'e' && *b != 'E'; ++b)
  {
    if(*b == '.') { after_point = true; continue; }
    if(!after_point)
    {
      if(seen_nonzero || *b != '0') { seen_nonzero = true; ++digits_before_point; }
    }
    else if(!seen_nonzero)
    {
      if(*b == '0') ++zeros_after_point;
      else seen_nonzero = true;
    }
  }
  lead = (digits_before_point > 0) ? digits_before_point - 1 : -zeros_after_point - 1;
  long long exponent = 0;
  if(b != e)
  {
    ++b; // 'e'
    bool eneg = false;
    if(b != e && (*b == '-' || *b == '+')) { eneg = (*b == '-'); ++b; }
    for(; b != e; ++b)
      if(exponent < 100000000)
        exponent = exponent * 10 + (*b - '0');
    if(eneg)
      exponent = -exponent;
  }
  const double r = (lead + exponent > 0) ? std::numeric_limits<double>::infinity() : 0.0;
  return negative ? -r : r;
}

/// Parses the whole token `[b, e)` as a double (locale-independent; accepts a leading `+`,
/// `nan`, `inf`, `infinity` in any case); false if it is not a number.
inline bool parse_double(const char* b, const char* e, double& v)
{
  if(b == e)
    return false;
  const char* s = b;
  if(*s == '+')
  {
    ++s;
    if(s == e || *s == '+' || *s == '-')
      return false;
  }
  const std::from_chars_result r = std::from_chars(s, e, v);
  if(r.ptr != e)
    return false;
  if(r.ec == std::errc())
    return true;
  if(r.ec == std::errc::result_out_of_range)
  {
    v = out_of_range_value(b, e);
    return true;
  }
  return false;
}

/// Result of `parse_integer()`.
enum class Int_parse { OK, OUT_OF_RANGE, NOT_AN_INTEGER };

/// Parses the whole token `[b, e)` as a decimal integer (accepts a leading `+`).
inline Int_parse parse_integer(const char* b, const char* e, long long& v)
{
  if(b == e)
    return Int_parse::NOT_AN_INTEGER;
  const char* s = b;
  if(*s == '+')
  {
    ++s;
    if(s == e || *s == '+' || *s == '-')
      return Int_parse::NOT_AN_INTEGER;
  }
  const std::from_chars_result r = std::from_chars(s, e, v, 10);
  if(r.ptr != e)
    return Int_parse::NOT_AN_INTEGER;
  if(r.ec == std::errc())
    return Int_parse::OK;
  if(r.ec == std::errc::result_out_of_range)
    return Int_parse::OUT_OF_RANGE;
  return Int_parse::NOT_AN_INTEGER;
}

/// Parses a non-negative count; false if the token is not one.
inline bool parse_count(const char* b, const char* e, std::size_t& n)
{
  long long v = 0;
  if(parse_integer(b, e, v) != Int_parse::OK || v < 0)
    return false;
  n = static_cast<std::size_t>(v);
  return true;
}

/// Parses a 0-based vertex index token; an index that cannot denote a vertex (negative or too
/// large) becomes `invalid_soup_index`. False if the token is not an integer.
inline bool parse_index(const char* b, const char* e, std::size_t& index)
{
  long long v = 0;
  const Int_parse r = parse_integer(b, e, v);
  if(r == Int_parse::NOT_AN_INTEGER)
    return false;
  index = (r == Int_parse::OK && v >= 0) ? static_cast<std::size_t>(v) : invalid_soup_index;
  return true;
}

// ------------------------------------------------------------------------------------------------
// text cursor

/// A cursor over text with line counting, tokens separated by blanks, `#` comments to the end of
/// the line, and optionally OBJ's backslash line continuation.
class Text_cursor
{
public:
  /// Cursor over `[b, e)`; a leading UTF-8 byte order mark is skipped.
  Text_cursor(const char* b, const char* e, bool continuation = false)
    : p_(b), end_(e), continuation_(continuation)
  {
    if(end_ - p_ >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF &&
       static_cast<unsigned char>(p_[1]) == 0xBB && static_cast<unsigned char>(p_[2]) == 0xBF)
      p_ += 3;
  }

  /// 1-based number of the line the cursor is on.
  std::size_t line() const { return line_; }

  /// True at the end of the current line (end of text, newline or comment).
  bool at_line_end()
  {
    skip_blanks();
    return p_ == end_ || *p_ == '\n' || *p_ == '#';
  }

  /// Next token of the current line, if any.
  bool token_in_line(const char*& b, const char*& e)
  {
    if(at_line_end())
      return false;
    b = p_;
    while(p_ != end_ && !is_blank(*p_) && *p_ != '\n' && *p_ != '#')
      ++p_;
    e = p_;
    return true;
  }

  /// Moves to the beginning of the next line.
  void skip_line()
  {
    while(p_ != end_ && *p_ != '\n')
      ++p_;
    if(p_ != end_)
    {
      ++p_;
      ++line_;
    }
  }

  /// Moves to the first token at or after the cursor, skipping blank and comment lines;
  /// false at the end of the text.
  bool next_content_line()
  {
    for(;;)
    {
      if(!at_line_end())
        return true;
      if(p_ == end_)
        return false;
      skip_line();
    }
  }

  /// Next token, on this line or a following one.
  bool next_token(const char*& b, const char*& e)
  {
    return next_content_line() && token_in_line(b, e);
  }

  /// The rest of the text, from the cursor.
  const char* position() const { return p_; }

private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  void skip_blanks()
  {
    for(;;)
    {
      while(p_ != end_ && is_blank(*p_))
        ++p_;
      if(continuation_ && p_ != end_ && *p_ == '\\')
      {
        const char* q = p_ + 1;
        while(q != end_ && (*q == '\r' || *q == ' ' || *q == '\t'))
          ++q;
        if(q != end_ && *q == '\n')
        {
          p_ = q + 1;
          ++line_;
          continue;
        }
        if(q == end_)
        {
          p_ = q;
          continue;
        }
      }
      break;
    }
  }

  const char* p_;
  const char* end_;
  std::size_t line_ = 1;
  bool continuation_;
};

/// A token `[first, second)` of the text being parsed.
typedef std::pair<const char*, const char*> Token;

/// Runs the parser `parse` on the buffer `[b, e)` into a new soup: `soup` is replaced on success
/// and left unchanged on failure; `*detail` (if not null) receives the parser's message on
/// failure and is cleared on success.
template <class Parser>
Status read_soup_buffer(Parser parse, const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  Polygon_soup result;
  std::string message;
  const Status s = parse(b, e, result, &message);
  if(s != Status::OK)
    return fail(s, detail, message);
  std::swap(soup, result);
  if(detail != nullptr)
    detail->clear();
  return Status::OK;
}

} // namespace internal
/// \endcond

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_INTERNAL_TEXT_CURSOR_H
