#include "core/error.h"

namespace glint {

namespace {

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0.
size_t utf8_sequence(const std::string& text, size_t i) {
    const auto byte = [&](size_t k) { return k < text.size() ? uint8_t(text[k]) : uint8_t(0); };
    const uint8_t lead = byte(i);
    size_t length = 0;
    uint8_t low = 0x80, high = 0xBF;  // the range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) low = 0xA0;
        if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) low = 0x90;
        if (lead == 0xF4) high = 0x8F;
    } else {
        return 0;
    }
    if (byte(i + 1) < low || byte(i + 1) > high) return 0;
    for (size_t k = 2; k < length; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
    return length;
}

}  // namespace

std::string printable_line(const std::string& text, size_t longest) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    size_t i = 0;
    while (i < text.size() && out.size() < longest) {
        const uint8_t c = uint8_t(text[i]);
        if (c == '\n' || c == '\r' || c == '\t') {
            out += ' ';
            ++i;
        } else if (c >= 0x20 && c < 0x7F) {
            out += char(c);
            ++i;
        } else if (size_t n = c >= 0x80 ? utf8_sequence(text, i) : 0) {
            out.append(text, i, n);
            i += n;
        } else {
            out += {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
            ++i;
        }
    }
    if (i < text.size()) out += "… (" + std::to_string(text.size() - i) + " more bytes)";
    return out;
}

std::string InputError::format(const std::string& file, const std::string& place,
                               const std::string& what) {
    std::string out = file;
    if (!place.empty()) out += (out.empty() ? "" : ":") + place;
    out = out.empty() ? what : out + ": " + what;
    // A value echoed from a hostile file (a 5 MB string) is cut.
    return printable_line(out, 600);
}

}  // namespace glint
