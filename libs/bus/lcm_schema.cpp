#include "bus/lcm_schema.h"

#include <algorithm>
#include <cctype>
#include <functional>

namespace cairn::bus {
namespace {

struct Token {
  std::string text;
  int line = 0;
  bool comment = false;
};

// Identifiers (with dots), numbers, single punctuation characters and comments.
std::vector<Token> tokenize(const std::string& file, const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      const size_t end = std::min(text.find('\n', i), text.size());
      tokens.push_back({text.substr(i + 2, end - i - 2), line, true});
      i = end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      if (end == std::string::npos) throw LcmSchemaError(file + ":" + std::to_string(line) + ": unterminated comment");
      const std::string body = text.substr(i + 2, end - i - 2);
      tokens.push_back({body, line, true});
      line += static_cast<int>(std::count(body.begin(), body.end(), '\n'));
      i = end + 2;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-') {
      size_t end = i;
      while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_' ||
                                   text[end] == '.' || text[end] == '-')) {
        ++end;
      }
      tokens.push_back({text.substr(i, end - i), line, false});
      i = end;
    } else {
      tokens.push_back({std::string(1, c), line, false});
      ++i;
    }
  }
  return tokens;
}

const std::map<std::string, Primitive>& primitives() {
  static const std::map<std::string, Primitive> table{
      {"int8_t", Primitive::kInt8},   {"int16_t", Primitive::kInt16}, {"int32_t", Primitive::kInt32},
      {"int64_t", Primitive::kInt64}, {"byte", Primitive::kByte},     {"float", Primitive::kFloat},
      {"double", Primitive::kDouble}, {"string", Primitive::kString}, {"boolean", Primitive::kBoolean}};
  return table;
}

}  // namespace

int encodedSize(Primitive p) {
  switch (p) {
    case Primitive::kInt8:
    case Primitive::kByte:
    case Primitive::kBoolean:
      return 1;
    case Primitive::kInt16:
      return 2;
    case Primitive::kInt32:
    case Primitive::kFloat:
      return 4;
    case Primitive::kInt64:
    case Primitive::kDouble:
      return 8;
    case Primitive::kString:
      return 5;  // length and the terminating NUL
    case Primitive::kStruct:
      break;
  }
  return 0;
}

namespace {

// lcm-gen's signature of a struct's members (lcmgen.c: lcm_struct_hash): the hash rolls
// in each member's name, its type when primitive, and its dimensions.
int64_t hashUpdate(int64_t v, char c) {
  const uint64_t u = static_cast<uint64_t>(v);
  const uint64_t shifted = (u << 8) ^ static_cast<uint64_t>(v >> 55);  // arithmetic shift, as in C
  return static_cast<int64_t>(shifted + static_cast<uint64_t>(static_cast<int64_t>(c)));
}

int64_t hashString(int64_t v, const std::string& s) {
  v = hashUpdate(v, static_cast<char>(s.size()));
  for (char c : s) v = hashUpdate(v, c);
  return v;
}

int64_t memberHash(const LcmStruct& s) {
  int64_t v = 0x12345678;
  for (const LcmField& f : s.fields) {
    v = hashString(v, f.name);
    if (f.type != Primitive::kStruct) v = hashString(v, f.type_name);
    v = hashUpdate(v, static_cast<char>(f.dimensions.size()));
    for (const LcmDimension& d : f.dimensions) {
      v = hashUpdate(v, static_cast<char>(d.variable ? 1 : 0));
      v = hashString(v, d.variable ? d.field : std::to_string(d.size));
    }
  }
  return v;
}

class Parser {
 public:
  Parser(std::string file, std::vector<Token> tokens) : file_(std::move(file)), tokens_(std::move(tokens)) {}

  void parseFile(std::vector<std::unique_ptr<LcmStruct>>* out) {
    while (peek()) {
      const Token& t = next();
      if (t.text == "package") {
        package_ = next().text;
        expect(";");
      } else if (t.text == "struct") {
        out->push_back(parseStruct());
      } else {
        fail(t, "expected 'package' or 'struct', got '" + t.text + "'");
      }
    }
  }

 private:
  std::unique_ptr<LcmStruct> parseStruct() {
    auto s = std::make_unique<LcmStruct>();
    s->package = package_;
    s->name = next().text;
    s->file = file_;
    expect("{");
    while (!consume("}")) {
      if (consume("const")) {
        skipConst();
        continue;
      }
      const Token& type = next();
      do {
        LcmField field;
        field.type_name = type.text;
        const auto primitive = primitives().find(type.text);
        field.type = primitive == primitives().end() ? Primitive::kStruct : primitive->second;
        field.name = next().text;
        while (consume("[")) {
          const Token& size = next();
          LcmDimension dim;
          if (std::isdigit(static_cast<unsigned char>(size.text[0]))) {
            dim.size = std::stoll(size.text);
          } else {
            dim.variable = true;
            dim.field = size.text;
            checkSizingField(*s, size);
          }
          field.dimensions.push_back(dim);
          expect("]");
        }
        s->fields.push_back(field);
      } while (consume(","));
      const Token& semicolon = expect(";");
      // The comment that ends the member's line documents it.
      if (pos_ < tokens_.size() && tokens_[pos_].comment && tokens_[pos_].line == semicolon.line &&
          tokens_[pos_].text.find("@nonfinite") != std::string::npos) {
        s->fields.back().nonfinite_ok = true;
      }
    }
    return s;
  }

  void checkSizingField(const LcmStruct& s, const Token& at) {
    for (const LcmField& f : s.fields) {
      if (f.name != at.text) continue;
      if (!f.dimensions.empty() ||
          (f.type != Primitive::kInt8 && f.type != Primitive::kInt16 && f.type != Primitive::kInt32 &&
           f.type != Primitive::kInt64)) {
        fail(at, "array size '" + at.text + "' is not an integer field");
      }
      return;
    }
    fail(at, "array size '" + at.text + "' is not an earlier field");
  }

  void skipConst() {
    while (!consume(";")) next();
  }

  const Token* peek() {
    while (pos_ < tokens_.size() && tokens_[pos_].comment) ++pos_;
    return pos_ < tokens_.size() ? &tokens_[pos_] : nullptr;
  }
  const Token& next() {
    const Token* t = peek();
    if (!t) throw LcmSchemaError(file_ + ": unexpected end of file");
    ++pos_;
    return *t;
  }
  bool consume(const std::string& text) {
    const Token* t = peek();
    if (!t || t->text != text) return false;
    ++pos_;
    return true;
  }
  const Token& expect(const std::string& text) {
    const Token& t = next();
    if (t.text != text) fail(t, "expected '" + text + "', got '" + t.text + "'");
    return t;
  }
  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    throw LcmSchemaError(file_ + ":" + std::to_string(t.line) + ": " + what);
  }

  std::string file_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::string package_;
};

}  // namespace

LcmSchemas LcmSchemas::parse(const std::vector<std::pair<std::string, std::string>>& files) {
  LcmSchemas schemas;
  for (const auto& [file, text] : files) Parser(file, tokenize(file, text)).parseFile(&schemas.structs_);
  for (const auto& s : schemas.structs_) {
    schemas.by_name_[s->fullName()] = s.get();
    schemas.by_name_.emplace(s->name, s.get());
  }
  for (const auto& s : schemas.structs_) {
    for (LcmField& f : s->fields) {
      if (f.type != Primitive::kStruct) continue;
      const std::string qualified = f.type_name.find('.') == std::string::npos && !s->package.empty()
                                        ? s->package + "." + f.type_name
                                        : f.type_name;
      const auto it = schemas.by_name_.find(qualified);
      if (it == schemas.by_name_.end()) throw LcmSchemaError(s->file + ": " + s->name + "." + f.name + ": unknown type " + f.type_name);
      f.nested = it->second;
    }
    s->base_hash = memberHash(*s);
    s->has_utime = !s->fields.empty() && s->fields[0].name == "utime" && s->fields[0].type == Primitive::kInt64 &&
                   s->fields[0].dimensions.empty();
  }
  // Fingerprints and minimum sizes include nested types; a type that contains itself adds 0,
  // as the generated code does.
  std::function<uint64_t(const LcmStruct&, std::vector<const LcmStruct*>&)> fingerprint =
      [&](const LcmStruct& s, std::vector<const LcmStruct*>& parents) -> uint64_t {
    if (std::find(parents.begin(), parents.end(), &s) != parents.end()) return 0;
    parents.push_back(&s);
    uint64_t hash = static_cast<uint64_t>(s.base_hash);
    for (const LcmField& f : s.fields) {
      if (f.nested) hash += fingerprint(*f.nested, parents);
    }
    parents.pop_back();
    return (hash << 1) + ((hash >> 63) & 1);
  };
  std::function<int(const LcmStruct&, int)> minSize = [&](const LcmStruct& s, int depth) -> int {
    if (depth > 32) throw LcmSchemaError(s.file + ": " + s.name + " nests itself");
    int64_t total = 0;
    for (const LcmField& f : s.fields) {
      int64_t count = 1;
      for (const LcmDimension& d : f.dimensions) count *= d.variable ? 0 : d.size;
      total += count * (f.nested ? minSize(*f.nested, depth + 1) : encodedSize(f.type));
    }
    return static_cast<int>(std::min<int64_t>(total, 1 << 30));
  };
  for (const auto& s : schemas.structs_) {
    std::vector<const LcmStruct*> parents;
    s->fingerprint = static_cast<int64_t>(fingerprint(*s, parents));
    s->min_encoded_size = std::max(1, minSize(*s, 0));
    schemas.by_fingerprint_[s->fingerprint] = s.get();
  }
  return schemas;
}

const LcmSchemas& LcmSchemas::cairn() {
  static const LcmSchemas schemas = parse(embeddedLcmTexts());
  return schemas;
}

const LcmStruct* LcmSchemas::byFingerprint(int64_t fingerprint) const {
  const auto it = by_fingerprint_.find(fingerprint);
  return it == by_fingerprint_.end() ? nullptr : it->second;
}

const LcmStruct* LcmSchemas::byName(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : it->second;
}

}  // namespace cairn::bus
