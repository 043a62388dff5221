// SPDX-License-Identifier: Apache-2.0
#include "record.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "campaign.hpp"

namespace auv::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string pairsJson(const std::vector<std::pair<std::string, double>>& kv) {
  std::string s = "{";
  for (std::size_t i = 0; i < kv.size(); ++i) s += (i ? ", " : "") + jsonString(kv[i].first) + ": " + jsonNumber(kv[i].second);
  return s + "}";
}

std::string arrayJson(const std::array<double, kNumThrusters>& a) {
  std::string s = "[";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + jsonNumber(a[i]);
  return s + "]";
}

// A small JSON reader for the lines jsonLine() writes: objects, arrays, strings, numbers,
// true/false/null. Nesting is bounded so that a hostile line cannot exhaust the stack.
struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  double number = 0;
  bool boolean = false;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  const Json* get(const char* key) const {
    for (const auto& m : members)
      if (m.first == key) return &m.second;
    return nullptr;
  }
};

constexpr int kMaxDepth = 8;

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}

  bool document(Json& out, std::string& error) {
    if (!value(out, 0)) {
      error = why_ + " at column " + std::to_string(i_ + 1);
      return false;
    }
    blanks();
    if (i_ != s_.size()) {
      error = "trailing text at column " + std::to_string(i_ + 1);
      return false;
    }
    return true;
  }

 private:
  void blanks() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n')) ++i_;
  }
  bool bad(const char* what) {
    why_ = what;
    return false;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return bad("unknown literal");
    i_ += w.size();
    return true;
  }
  bool string(std::string& out) {
    ++i_;  // the opening quote
    while (i_ < s_.size()) {
      const char ch = s_[i_++];
      if (ch == '"') return true;
      if (static_cast<unsigned char>(ch) < 0x20) return bad("control character in a string");
      if (ch != '\\') {
        out += ch;
        continue;
      }
      if (i_ >= s_.size()) break;
      const char e = s_[i_++];
      switch (e) {
        case '"': case '\\': case '/': out += e; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) return bad("short \\u escape");
          unsigned v = 0;
          for (int k = 0; k < 4; ++k) {
            const char h = s_[i_++];
            v <<= 4;
            if (h >= '0' && h <= '9') v |= static_cast<unsigned>(h - '0');
            else if (h >= 'a' && h <= 'f') v |= static_cast<unsigned>(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F') v |= static_cast<unsigned>(h - 'A' + 10);
            else return bad("bad \\u escape");
          }
          if (v >= 0x80) return bad("\\u escape beyond ASCII (not written by auv-sweep)");
          out += static_cast<char>(v);
          break;
        }
        default: return bad("bad escape");
      }
    }
    return bad("unterminated string");
  }
  bool value(Json& out, int depth) {
    if (depth > kMaxDepth) return bad("nested too deeply");
    blanks();
    if (i_ >= s_.size()) return bad("unexpected end");
    const char ch = s_[i_];
    if (ch == '{') {
      out.type = Json::Type::kObject;
      ++i_;
      blanks();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        blanks();
        if (i_ >= s_.size() || s_[i_] != '"') return bad("expected a key");
        std::string key;
        if (!string(key)) return false;
        blanks();
        if (i_ >= s_.size() || s_[i_] != ':') return bad("expected ':'");
        ++i_;
        Json v;
        if (!value(v, depth + 1)) return false;
        out.members.push_back({key, v});
        blanks();
        if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
        return bad("expected ',' or '}'");
      }
    }
    if (ch == '[') {
      out.type = Json::Type::kArray;
      ++i_;
      blanks();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      for (;;) {
        Json v;
        if (!value(v, depth + 1)) return false;
        out.items.push_back(v);
        blanks();
        if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
        if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
        return bad("expected ',' or ']'");
      }
    }
    if (ch == '"') {
      out.type = Json::Type::kString;
      return string(out.text);
    }
    if (ch == 'n') return out.type = Json::Type::kNull, literal("null");
    if (ch == 't') return out.type = Json::Type::kBool, out.boolean = true, literal("true");
    if (ch == 'f') return out.type = Json::Type::kBool, literal("false");
    // A number: JSON's characters only, then strtod over exactly them.
    const std::size_t from = i_;
    while (i_ < s_.size() && std::string("+-0123456789.eE").find(s_[i_]) != std::string::npos) ++i_;
    if (i_ == from) return bad("unexpected character");
    const std::string num = s_.substr(from, i_ - from);
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(num.c_str(), &end);
    if (errno != 0 || end != num.c_str() + num.size() || !std::isfinite(d)) return bad("bad number");
    out.type = Json::Type::kNumber;
    out.number = d;
    return true;
  }

  const std::string& s_;
  std::size_t i_ = 0;
  std::string why_;
};

bool numberOrNull(const Json* j, double& out) {
  if (j == nullptr) return false;
  if (j->type == Json::Type::kNull) return out = kNaN, true;
  if (j->type != Json::Type::kNumber) return false;
  out = j->number;
  return true;
}

bool wholeNumber(const Json* j, std::uint64_t& out) {
  if (j == nullptr || j->type != Json::Type::kNumber || !(j->number >= 0) || j->number > 9007199254740992.0 ||
      j->number != std::floor(j->number))
    return false;
  out = static_cast<std::uint64_t>(j->number);
  return true;
}

bool pairs(const Json* j, std::vector<std::pair<std::string, double>>& out) {
  if (j == nullptr || j->type != Json::Type::kObject) return false;
  for (const auto& m : j->members) {
    if (m.second.type != Json::Type::kNumber) return false;
    out.push_back({m.first, m.second.number});
  }
  return true;
}

bool thrusters(const Json* j, std::array<double, kNumThrusters>& out) {
  if (j == nullptr) return false;
  if (j->type == Json::Type::kNull) return out.fill(kNaN), true;
  if (j->type != Json::Type::kArray || j->items.size() != kNumThrusters) return false;
  for (std::size_t i = 0; i < kNumThrusters; ++i)
    if (!numberOrNull(&j->items[i], out[i])) return false;
  return true;
}

}  // namespace

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
      o += b;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

std::string jsonNumber(double v) { return std::isfinite(v) ? exactNumber(v) : std::string("null"); }

Activity thrustActivity(const std::vector<sim::SampleRow>& rows, double control_period_s) {
  Activity a;
  std::array<std::size_t, kNumThrusters> saturated{};
  std::array<bool, kNumThrusters> finite;
  finite.fill(true);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t i = 0; i < kNumThrusters; ++i) {
      const double c = rows[k].cmd_pct[i];
      if (k > 0) a.tv_pct[i] += std::fabs(c - rows[k - 1].cmd_pct[i]);
      if (!std::isfinite(c)) finite[i] = false;  // checked first: comparing a NaN raises FE_INVALID
      else if (std::fabs(c) >= kSaturationPct) ++saturated[i];
    }
  }
  // Counted, then scaled once: the same figure whatever the order of the rows.
  for (std::size_t i = 0; i < kNumThrusters; ++i)
    a.sat_s[i] = finite[i] ? static_cast<double>(saturated[i]) * control_period_s : kNaN;
  return a;
}

Record makeRecord(const std::string& condition, const std::vector<std::pair<std::string, double>>& point,
                  std::uint64_t point_index, std::uint64_t seed_index, std::uint64_t seed,
                  const std::vector<std::pair<std::string, double>>& drawn, const sim::CaseResult& r,
                  double control_period_s) {
  Record rec;
  rec.condition = condition;
  rec.point = point;
  rec.point_index = point_index;
  rec.controller = sim::lawName(r.law);
  rec.seed_index = seed_index;
  rec.seed = seed;
  rec.drawn = drawn;
  rec.status = sim::runStatusName(r.status);
  if (r.status != sim::RunStatus::kOk) {
    rec.avg_m = rec.max_m = rec.tv_total_pct = rec.sat_total_s = kNaN;
    rec.tv_pct.fill(kNaN);
    rec.sat_s.fill(kNaN);
    return rec;
  }
  rec.avg_m = r.metrics.avg_m;
  rec.max_m = r.metrics.max_m;
  rec.converge_s = r.metrics.converge_s;
  const Activity a = thrustActivity(r.rows, control_period_s);
  rec.tv_pct = a.tv_pct;
  rec.sat_s = a.sat_s;
  for (std::size_t i = 0; i < kNumThrusters; ++i) {
    rec.tv_total_pct += a.tv_pct[i];
    rec.sat_total_s += a.sat_s[i];
  }
  return rec;
}

std::string jsonLine(const Record& r) {
  return "{\"condition\": " + jsonString(r.condition) + ", \"point\": " + pairsJson(r.point) +
         ", \"point_index\": " + std::to_string(r.point_index) +
         ", \"controller\": " + jsonString(r.controller) + ", \"seed_index\": " + std::to_string(r.seed_index) +
         ", \"seed\": " + std::to_string(r.seed) + ", \"drawn\": " + pairsJson(r.drawn) +
         ", \"status\": " + jsonString(r.status) + ", \"avg_m\": " + jsonNumber(r.avg_m) +
         ", \"max_m\": " + jsonNumber(r.max_m) +
         ", \"converge_s\": " + (r.converge_s < 0 ? std::string("null") : jsonNumber(r.converge_s)) +
         ", \"tv_pct\": " + arrayJson(r.tv_pct) + ", \"tv_total_pct\": " + jsonNumber(r.tv_total_pct) +
         ", \"sat_s\": " + arrayJson(r.sat_s) + ", \"sat_total_s\": " + jsonNumber(r.sat_total_s) + "}";
}

bool parseJsonLine(const std::string& line, Record& out, std::string& error) {
  Json j;
  if (!Reader(line).document(j, error)) return false;
  if (j.type != Json::Type::kObject) return error = "not a JSON object", false;
  Record r;
  auto missing = [&](const char* key) {
    error = std::string("missing or malformed \"") + key + "\"";
    return false;
  };
  const Json* v = j.get("condition");
  if (v == nullptr || v->type != Json::Type::kString) return missing("condition");
  r.condition = v->text;
  v = j.get("controller");
  if (v == nullptr || v->type != Json::Type::kString) return missing("controller");
  r.controller = v->text;
  v = j.get("status");
  if (v == nullptr || v->type != Json::Type::kString) return missing("status");
  r.status = v->text;
  if (!pairs(j.get("point"), r.point)) return missing("point");
  if (!wholeNumber(j.get("point_index"), r.point_index)) return missing("point_index");
  if (!pairs(j.get("drawn"), r.drawn)) return missing("drawn");
  if (!wholeNumber(j.get("seed_index"), r.seed_index)) return missing("seed_index");
  if (!wholeNumber(j.get("seed"), r.seed)) return missing("seed");
  if (!numberOrNull(j.get("avg_m"), r.avg_m)) return missing("avg_m");
  if (!numberOrNull(j.get("max_m"), r.max_m)) return missing("max_m");
  if (!numberOrNull(j.get("converge_s"), r.converge_s)) return missing("converge_s");
  if (std::isnan(r.converge_s)) r.converge_s = -1;
  if (!thrusters(j.get("tv_pct"), r.tv_pct)) return missing("tv_pct");
  if (!thrusters(j.get("sat_s"), r.sat_s)) return missing("sat_s");
  if (!numberOrNull(j.get("tv_total_pct"), r.tv_total_pct)) return missing("tv_total_pct");
  if (!numberOrNull(j.get("sat_total_s"), r.sat_total_s)) return missing("sat_total_s");
  out = r;
  return true;
}

}  // namespace auv::sweep
