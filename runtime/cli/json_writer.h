#pragma once
// A minimal JSON object writer for the command line's machine-readable output.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace tether::cli {

class JsonWriter {
public:
    JsonWriter &begin() { return open('{'); }
    JsonWriter &end() { return close('}'); }
    JsonWriter &key(const std::string &k) {
        comma();
        out_ += quote(k) + ":";
        fresh_ = true;
        return *this;
    }
    JsonWriter &begin_array() { return open('['); }
    JsonWriter &end_array() { return close(']'); }
    JsonWriter &value(const std::string &s) { return raw(quote(s)); }
    JsonWriter &value(const char *s) { return raw(quote(s)); }
    JsonWriter &value(bool b) { return raw(b ? "true" : "false"); }
    JsonWriter &null() { return raw("null"); }
    JsonWriter &value(double d) {  // JSON has no NaN: null stands for it
        char buf[32];
        if (!std::isfinite(d)) return raw("null");
        std::snprintf(buf, sizeof buf, "%.9g", d);
        return raw(buf);
    }
    JsonWriter &value(long long n) { return raw(std::to_string(n)); }
    JsonWriter &value(unsigned long long n) { return raw(std::to_string(n)); }
    JsonWriter &value(int n) { return raw(std::to_string(n)); }
    JsonWriter &value(unsigned n) { return raw(std::to_string(n)); }
    JsonWriter &value(unsigned long n) { return raw(std::to_string(n)); }
    JsonWriter &raw_null() { return raw("null"); }
    const std::string &str() const { return out_; }

    static std::string quote(const std::string &s) {
        std::string q = "\"";
        for (const char c : s) {
            if (c == '"' || c == '\\') q += '\\', q += c;
            else if (c == '\n') q += "\\n";
            else if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                q += buf;
            } else q += c;
        }
        return q + "\"";
    }

private:
    void comma() {
        if (!fresh_) out_ += ',';
        fresh_ = false;
    }
    JsonWriter &open(char c) {
        comma();
        out_ += c;
        fresh_ = true;
        return *this;
    }
    JsonWriter &close(char c) {
        out_ += c;
        fresh_ = false;
        return *this;
    }
    JsonWriter &raw(const std::string &s) {
        comma();
        out_ += s;
        return *this;
    }
    std::string out_;
    bool fresh_ = true;
};

}  // namespace tether::cli
