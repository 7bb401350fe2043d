#include "core/io/yaml_fields.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace otslam::io {
namespace {

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string JoinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::filesystem::path file, std::string path, int parent_line)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      parent_line_(parent_line) {}

YamlField YamlField::LoadFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadString(text.str(), file);
}

YamlField YamlField::LoadString(const std::string& text, const std::filesystem::path& origin) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw InputError(origin, 0, "", "the file is empty");
    return YamlField(root, origin, "", 1);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "not valid YAML: " + e.msg);
  }
}

int YamlField::line() const {
  YAML::Mark mark = node_.Mark();
  return mark.is_null() ? parent_line_ : mark.line + 1;
}

void YamlField::Fail(const std::string& problem) const {
  throw InputError(file_, line(), path_, problem);
}

YamlField YamlField::Child(const YAML::Node& node, std::string path) const {
  return YamlField(node, file_, std::move(path), line());
}

bool YamlField::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlField YamlField::Required(const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a map with the key " + Quote(key));
  if (!Has(key)) {
    throw InputError(file_, line(), JoinPath(path_, key), "missing (it is required)");
  }
  return Child(node_[key], JoinPath(path_, key));
}

std::optional<YamlField> YamlField::Optional(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return Required(key);
}

std::string YamlField::KeyName(const YAML::Node& key) const {
  // YAML allows an empty key (": 1") and a list or a map as a key ("? [a, b]: 1"); none of our
  // files has one.
  if (!key.IsScalar()) {
    throw InputError(file_, key.Mark().is_null() ? line() : key.Mark().line + 1, path_,
                     key.IsNull() ? "a value without a key (expected 'name: value')"
                                  : "expected a plain name as a key, got a list or a map");
  }
  return key.Scalar();
}

std::vector<std::string> YamlField::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) keys.push_back(KeyName(kv.first));
  return keys;
}

void YamlField::ExpectOnlyKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) Fail("expected a map");
  for (const auto& kv : node_) {
    const std::string key = KeyName(kv.first);
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_, kv.first.Mark().line + 1, JoinPath(path_, key),
                       "unknown key (expected one of: " + list + ")");
    }
  }
}

std::vector<YamlField> YamlField::Elements() const {
  if (!node_.IsSequence()) Fail("expected a list");
  std::vector<YamlField> out;
  for (size_t i = 0; i < node_.size(); ++i) {
    out.push_back(Child(node_[i], path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<double> YamlField::Numbers(size_t n) const {
  if (!node_.IsSequence() || node_.size() != n) {
    Fail("expected a list of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const auto& e : Elements()) out.push_back(e.Number());
  return out;
}

std::string YamlField::Scalar(const char* expected) const {
  if (!node_.IsScalar()) Fail(std::string("expected ") + expected);
  return node_.Scalar();
}

double YamlField::Number() const {
  const std::string text = Scalar("a number");
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    // YAML spells infinities and NaN as .inf and .nan, which from_chars does not read.
    double special = 0.0;
    if (!YAML::convert<double>::decode(node_, special) || std::isfinite(special)) {
      Fail("expected a number, got " + Quote(text));
    }
    value = special;
  }
  if (!std::isfinite(value)) Fail("expected a finite number, got " + Quote(text));
  return value;
}

double YamlField::Number(double min, double max) const {
  const double value = Number();
  if (value < min || value > max) {
    std::ostringstream msg;
    msg << "expected a number from " << min << " to " << max << ", got " << value;
    Fail(msg.str());
  }
  return value;
}

double YamlField::PositiveNumber() const {
  const double value = Number();
  if (!(value > 0.0)) Fail("expected a positive number, got " + node_.Scalar());
  return value;
}

double YamlField::NonNegativeNumber() const {
  const double value = Number();
  if (value < 0.0) Fail("expected a number >= 0, got " + node_.Scalar());
  return value;
}

int YamlField::Integer() const {
  const std::string text = Scalar("an integer");
  int value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) Fail("expected an integer, got " + Quote(text));
  return value;
}

int YamlField::Integer(int min, int max) const {
  const int value = Integer();
  if (value < min || value > max) {
    Fail("expected an integer from " + std::to_string(min) + " to " + std::to_string(max) +
         ", got " + std::to_string(value));
  }
  return value;
}

bool YamlField::Bool() const {
  const std::string text = Scalar("true or false");
  if (text == "true") return true;
  if (text == "false") return false;
  Fail("expected true or false, got " + Quote(text));
}

std::string YamlField::String() const { return Scalar("a string"); }

std::string YamlField::Choice(const std::vector<std::string>& choices) const {
  const std::string text = Scalar("a string");
  for (const auto& c : choices) {
    if (c == text) return text;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail("expected one of " + list + ", got " + Quote(text));
}

std::filesystem::path YamlField::Path() const {
  std::filesystem::path p = String();
  if (p.is_relative()) p = file_.parent_path() / p;
  return p.lexically_normal();
}

double YamlField::NumberOr(const std::string& key, double fallback) const {
  return Has(key) ? Required(key).Number() : fallback;
}
double YamlField::PositiveNumberOr(const std::string& key, double fallback) const {
  return Has(key) ? Required(key).PositiveNumber() : fallback;
}
double YamlField::NonNegativeNumberOr(const std::string& key, double fallback) const {
  return Has(key) ? Required(key).NonNegativeNumber() : fallback;
}
int YamlField::IntegerOr(const std::string& key, int fallback) const {
  return Has(key) ? Required(key).Integer() : fallback;
}
bool YamlField::BoolOr(const std::string& key, bool fallback) const {
  return Has(key) ? Required(key).Bool() : fallback;
}
std::string YamlField::StringOr(const std::string& key, const std::string& fallback) const {
  return Has(key) ? Required(key).String() : fallback;
}

}  // namespace otslam::io
