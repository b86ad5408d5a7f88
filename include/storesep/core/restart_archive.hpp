#pragma once
/// @file
/// A plain-text archive for restart files (the role of report 003's SXDFRST file). Doubles are
/// written as hexadecimal floating point, so a run continued from a restart file is
/// bit-identical to one that never stopped. One class reads and writes, so a policy's
/// `serialize_state(Archive&)` is written once:
///
///   template <class Archive> void serialize_state(Archive& ar) {
///     ar.value("piston.active", active_);   // reads or writes, with the name checked on read
///   }
///
/// Format: a first line `storesep_restart <version>` (format_version below), then one item a
/// line, `name value...`; strings as `name <length> <bytes>`. A reader refuses any other
/// version before it reads an item: restart text is bound to the format that wrote it.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include "storesep/core/error.hpp"

namespace storesep::io {

class restart_archive {
 public:
  enum class mode { writing, reading };

  /// The restart format this build writes and reads. Raise it whenever the items a simulator
  /// or a policy writes change in name, number or meaning.
  static constexpr int format_version = 1;
  static constexpr const char* format_tag = "storesep_restart";

  /// An archive that writes into an internal buffer, starting with the format line.
  restart_archive() : mode_(mode::writing) { out_ << format_tag << ' ' << format_version << '\n'; }
  /// An archive that reads the given text.
  /// @throws invalid_input (`restart.format_version`) if the text does not start with this
  ///         build's format line.
  explicit restart_archive(std::string text) : mode_(mode::reading), in_(std::move(text)) { check_format(); }

  bool reading() const { return mode_ == mode::reading; }
  std::string text() const { return out_.str(); }

  template <class T>
    requires std::is_arithmetic_v<T>
  void value(const char* name, T& v) {
    if (!reading()) {
      out_ << name << ' ';
      put(v);
      out_ << '\n';
    } else {
      expect(name);
      get(v);
    }
  }

  template <class Derived>
  void vector(const char* name, Eigen::PlainObjectBase<Derived>& m) {
    if (!reading()) {
      out_ << name;
      for (Eigen::Index i = 0; i < m.size(); ++i) {
        out_ << ' ';
        put(m.coeffRef(i));
      }
      out_ << '\n';
    } else {
      expect(name);
      for (Eigen::Index i = 0; i < m.size(); ++i) get(m.coeffRef(i));
    }
  }

  /// After reading: nothing may be left (text written by another policy set has more items).
  /// @throws invalid_input naming the first item left over.
  void expect_end() {
    std::string tok;
    if (in_ >> tok)
      throw invalid_input("restart", "'" + tok + "' after the last item",
                          "the end of the restart text",
                          "the restart file was written by a different policy set or is damaged");
  }

  /// A count of items that follow, each at least `min_bytes_per_item` of text: on reading, a
  /// count the rest of the text cannot hold is an error before anything is allocated.
  /// @throws invalid_input naming the item.
  void count(const char* name, std::size_t& n, std::size_t min_bytes_per_item) {
    value(name, n);
    if (reading() && n > remaining() / std::max<std::size_t>(min_bytes_per_item, 1))
      fail(name, "a count the rest of the text can hold (at most " +
                     std::to_string(remaining() / std::max<std::size_t>(min_bytes_per_item, 1)) + ", got " +
                     std::to_string(n) + ")");
  }

  void string(const char* name, std::string& s) {
    if (!reading()) {
      out_ << name << ' ' << s.size() << ' ' << s << '\n';
    } else {
      expect(name);
      std::size_t n = 0;
      if (!(in_ >> n)) fail(name, "a string length");
      if (n > remaining())
        fail(name, "a string length within the rest of the text (" + std::to_string(remaining()) +
                       " bytes, got " + std::to_string(n) + ")");
      in_.get();  // the separating space
      s.resize(n);
      in_.read(s.data(), static_cast<std::streamsize>(n));
      if (!in_) fail(name, "a string of the stated length");
    }
  }

 private:
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
      std::ostringstream os;
      os << std::hexfloat << static_cast<double>(v);
      out_ << os.str();
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (v ? 1 : 0);
    } else {
      out_ << v;
    }
  }
  /// Reads one token into v; the whole token must be the value (a damaged digit is an error,
  /// not a shorter number).
  template <class T>
  void get(T& v) {
    std::string tok;
    if (!(in_ >> tok)) fail(last_.c_str(), "a value");
    if constexpr (std::is_floating_point_v<T>) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0')
        fail(last_.c_str(), "a floating-point number, got '" + tok + "'");
      v = static_cast<T>(d);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (tok != "0" && tok != "1") fail(last_.c_str(), "0 or 1, got '" + tok + "'");
      v = tok == "1";
    } else {
      std::istringstream is(tok);
      const bool negative_unsigned = std::is_unsigned_v<T> && !tok.empty() && tok[0] == '-';
      if (negative_unsigned || !(is >> v) || is.peek() != std::char_traits<char>::eof())
        fail(last_.c_str(), "an integer, got '" + tok + "'");
    }
  }
  void check_format() {
    std::string tag, version;
    in_ >> tag >> version;
    const std::string expected = std::string("a text that starts with '") + format_tag + " " +
                                 std::to_string(format_version) + "' (the restart format of this build)";
    if (tag != format_tag)
      throw invalid_input("restart.format_version", tag.empty() ? std::string("no format line") : "'" + tag + "'",
                          expected, "this is not storesep restart text, or it was written before restart "
                                    "formats had versions (storesep 0.1)");
    if (version != std::to_string(format_version))
      throw invalid_input("restart.format_version", "'" + version + "'", expected,
                          "the text was written by another storesep version: resume it with that version");
  }
  void expect(const char* name) {
    std::string tok;
    in_ >> tok;
    last_ = name;
    if (tok != name)
      throw invalid_input("restart." + std::string(name), "'" + tok + "'",
                          "the item '" + std::string(name) + "'",
                          "the restart file was written by a different policy set or is damaged");
  }
  /// Bytes of text not read yet.
  std::size_t remaining() {
    const std::streampos at = in_.tellg();
    if (at < 0) return 0;
    const std::size_t pos = static_cast<std::size_t>(at), size = in_.str().size();
    return pos < size ? size - pos : 0;
  }
  [[noreturn]] void fail(const char* name, const std::string& what) {
    throw invalid_input("restart." + std::string(name), "unreadable", what);
  }

  mode mode_;
  std::ostringstream out_;
  std::istringstream in_;
  std::string last_;
};

}  // namespace storesep::io
