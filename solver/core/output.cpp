#include "core/output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <system_error>

namespace edem {

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  temp_ = final_;
  temp_ += ".partial";
  stream_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!stream_) throw std::runtime_error("cannot write " + temp_.string());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

void AtomicFile::commit() {
  stream_.flush();
  if (!stream_) throw std::runtime_error("write failed: " + temp_.string());
  stream_.close();
  std::filesystem::rename(temp_, final_);
  committed_ = true;
}

std::string num(double v) {
  if (v == 0) return "0";  // also folds -0
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string num_time(double t, double dt) {
  if (!(dt > 0) || !std::isfinite(t) || t < 0) return num(t);
  const double steps = std::round(t / dt);
  if (steps > 1e15 || std::abs(steps * dt - t) > 1e-6 * dt) return num(t);
  // dt = mantissa x 10^exponent, from its shortest decimal form; the product with the
  // step count is done on the decimal digits (it may pass 64 bits).
  const std::string d = num(dt);
  std::string digits;
  int exponent = 0;
  bool point = false;
  std::size_t k = 0;
  for (; k < d.size() && d[k] != 'e'; ++k) {
    if (d[k] == '.') {
      point = true;
      continue;
    }
    digits += d[k];
    if (point) --exponent;
  }
  if (k < d.size()) exponent += std::stoi(d.substr(k + 1));
  const auto n = static_cast<std::uint64_t>(steps);
  std::uint64_t carry = 0;  // a digit times n plus the carry stays below 2^64 (n <= 1e15)
  for (auto it = digits.rbegin(); it != digits.rend(); ++it) {
    const std::uint64_t v = static_cast<std::uint64_t>(*it - '0') * n + carry;
    *it = static_cast<char>('0' + v % 10);
    carry = v / 10;
  }
  for (; carry > 0; carry /= 10) digits.insert(digits.begin(), static_cast<char>('0' + carry % 10));
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
  if (exponent >= 0) return digits == "0" ? digits : digits + std::string(exponent, '0');
  const std::size_t decimals = static_cast<std::size_t>(-exponent);
  if (digits.size() <= decimals) digits.insert(0, decimals + 1 - digits.size(), '0');
  std::string out =
      digits.substr(0, digits.size() - decimals) + '.' + digits.substr(digits.size() - decimals);
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  return out;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace edem
