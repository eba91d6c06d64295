#include "io/pbrt_tokens.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace glint {

std::vector<PbrtToken> tokenize_pbrt(const std::string& text, const std::string& source) {
    std::vector<PbrtToken> out;
    int line = 1;
    size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            ++i;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
        } else if (c == '[' || c == ']') {
            out.push_back(
                {c == '[' ? PbrtToken::Kind::kOpen : PbrtToken::Kind::kClose, "", 0.0, line});
            ++i;
        } else if (c == '"') {
            const size_t end = text.find('"', i + 1);
            if (end == std::string::npos || text.find('\n', i + 1) < end)
                throw InputError(source, std::to_string(line), "unterminated string");
            out.push_back({PbrtToken::Kind::kString, text.substr(i + 1, end - i - 1), 0.0, line});
            i = end + 1;
        } else {
            size_t end = i;
            while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
                   text[end] != '[' && text[end] != ']' && text[end] != '"' && text[end] != '#')
                ++end;
            const std::string word = text.substr(i, end - i);
            i = end;
            if (std::isalpha(static_cast<unsigned char>(word[0]))) {
                out.push_back({PbrtToken::Kind::kWord, word, 0.0, line});
                continue;
            }
            char* stop = nullptr;
            const double v = std::strtod(word.c_str(), &stop);
            if (stop != word.c_str() + word.size() || !std::isfinite(v))
                throw InputError(source, std::to_string(line), "'" + word + "' is not a number");
            out.push_back({PbrtToken::Kind::kNumber, word, v, line});
        }
    }
    return out;
}

const PbrtParameter* PbrtParameters::find(const std::string& name) const {
    for (const PbrtParameter& p : list)
        if (p.name == name) {
            p.used = true;
            return &p;
        }
    return nullptr;
}

double PbrtParameters::number(const std::string& name, double fallback) const {
    const PbrtParameter* p = find(name);
    return p && !p->numbers.empty() ? p->numbers[0] : fallback;
}

bool PbrtParameters::triple(const std::string& name, double out[3]) const {
    const PbrtParameter* p = find(name);
    if (!p || p->numbers.size() < 3) return false;
    for (int k = 0; k < 3; ++k) out[k] = p->numbers[size_t(k)];
    return true;
}

std::string PbrtParameters::string(const std::string& name, const std::string& fallback) const {
    const PbrtParameter* p = find(name);
    return p && !p->strings.empty() ? p->strings[0] : fallback;
}

bool PbrtParameters::boolean(const std::string& name, bool fallback) const {
    const PbrtParameter* p = find(name);
    return p && !p->bools.empty() ? p->bools[0] : fallback;
}

std::vector<std::string> PbrtParameters::unused() const {
    std::vector<std::string> out;
    for (const PbrtParameter& p : list)
        if (!p.used) out.push_back(p.type + " " + p.name);
    return out;
}

PbrtParameters read_pbrt_parameters(const std::vector<PbrtToken>& tokens, size_t& pos,
                                    const std::string& source) {
    PbrtParameters out;
    while (pos < tokens.size() && tokens[pos].kind == PbrtToken::Kind::kString) {
        const PbrtToken& declaration = tokens[pos++];
        std::istringstream words(declaration.text);
        PbrtParameter p;
        p.line = declaration.line;
        words >> p.type >> p.name;
        const std::string place = std::to_string(declaration.line);
        if (p.name.empty())
            throw InputError(source, place,
                             "parameter \"" + declaration.text + "\" needs a type and a name");
        auto take = [&](const PbrtToken& t) {
            if (p.type == "string" || p.type == "texture" || p.type == "spectrum") {
                if (t.kind == PbrtToken::Kind::kString) return p.strings.push_back(t.text);
                if (p.type == "spectrum" && t.kind == PbrtToken::Kind::kNumber)
                    return p.numbers.push_back(t.number);
            } else if (p.type == "bool") {
                if (t.kind == PbrtToken::Kind::kWord || t.kind == PbrtToken::Kind::kString) {
                    if (t.text == "true" || t.text == "false")
                        return p.bools.push_back(t.text == "true");
                }
            } else if (t.kind == PbrtToken::Kind::kNumber) {
                return p.numbers.push_back(t.number);
            }
            throw InputError(source, std::to_string(t.line),
                             "unexpected value in parameter \"" + declaration.text + "\"");
        };
        if (pos >= tokens.size()) throw InputError(source, place, "parameter without a value");
        if (tokens[pos].kind == PbrtToken::Kind::kOpen) {
            ++pos;
            while (pos < tokens.size() && tokens[pos].kind != PbrtToken::Kind::kClose)
                take(tokens[pos++]);
            if (pos >= tokens.size()) throw InputError(source, place, "unclosed '['");
            ++pos;
        } else {
            take(tokens[pos++]);
        }
        out.list.push_back(std::move(p));
    }
    return out;
}

}  // namespace glint
