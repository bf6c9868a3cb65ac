#pragma once

// A minimal streaming JSON writer for the command-line tool's output. Commas and nesting are tracked, so a
// command writes values in order:
//
//     JsonWriter json(std::cout);
//     json.beginObject().key("valid").value(true).key("radii").beginArray().value(0.1).endArray().endObject();
//
// Numbers are written with the shortest representation that reads back to the same double; non-finite numbers
// (JSON has none) become null.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace burstar::cli
{
    class JsonWriter
    {
    public:
        /// indent > 0 pretty-prints with that many spaces per level; 0 writes one line.
        explicit JsonWriter(std::ostream &out, int indent = 0) : out_(out), indent_(indent) {}

        JsonWriter &beginObject() { return open('{'); }
        JsonWriter &endObject() { return close('}'); }
        JsonWriter &beginArray() { return open('['); }
        JsonWriter &endArray() { return close(']'); }

        /// The key of the next member of the current object.
        JsonWriter &key(std::string_view name)
        {
            separate();
            writeString(name);
            out_ << (indent_ > 0 ? ": " : ":");
            afterKey_ = true;
            return *this;
        }

        JsonWriter &value(double number)
        {
            separate();
            writeNumber(number);
            return *this;
        }
        JsonWriter &value(int number) { return integer(number); }
        JsonWriter &value(long number) { return integer(number); }
        JsonWriter &value(long long number) { return integer(number); }
        JsonWriter &value(unsigned number) { return integer(number); }
        JsonWriter &value(unsigned long number) { return integer(number); }
        JsonWriter &value(unsigned long long number) { return integer(number); }
        JsonWriter &value(bool flag)
        {
            separate();
            out_ << (flag ? "true" : "false");
            return *this;
        }
        JsonWriter &value(std::string_view text)
        {
            separate();
            writeString(text);
            return *this;
        }
        JsonWriter &value(const char *text) { return value(std::string_view(text)); }
        JsonWriter &value(const std::string &text) { return value(std::string_view(text)); }
        JsonWriter &null()
        {
            separate();
            out_ << "null";
            return *this;
        }

        /// An array of numbers in one call.
        template <typename Range>
        JsonWriter &numbers(const Range &range)
        {
            beginArray();
            for (const auto &number : range)
                value(static_cast<double>(number));
            return endArray();
        }

        /// key(name).value(v) in one call.
        template <typename T>
        JsonWriter &member(std::string_view name, const T &v)
        {
            key(name);
            return value(v);
        }

        static std::string escape(std::string_view text)
        {
            std::string escaped;
            escaped.reserve(text.size() + 2);
            for (char c : text)
            {
                switch (c)
                {
                    case '"':
                        escaped += "\\\"";
                        break;
                    case '\\':
                        escaped += "\\\\";
                        break;
                    case '\b':
                        escaped += "\\b";
                        break;
                    case '\f':
                        escaped += "\\f";
                        break;
                    case '\n':
                        escaped += "\\n";
                        break;
                    case '\r':
                        escaped += "\\r";
                        break;
                    case '\t':
                        escaped += "\\t";
                        break;
                    default:
                        if (static_cast<unsigned char>(c) < 0x20)
                        {
                            static const char hex[] = "0123456789abcdef";
                            escaped += "\\u00";
                            escaped += hex[(c >> 4) & 0xf];
                            escaped += hex[c & 0xf];
                        }
                        else
                            escaped += c;  // UTF-8 passes through unchanged
                }
            }
            return escaped;
        }

        /// Shortest round-trip text of a finite double; "null" otherwise.
        static std::string formatNumber(double number)
        {
            if (!std::isfinite(number))
                return "null";
            char buffer[32];
            const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
            return std::string(buffer, result.ptr);
        }

    private:
        struct Level
        {
            char close;
            bool empty;
        };

        template <typename T>
        JsonWriter &integer(T number)
        {
            separate();
            out_ << number;
            return *this;
        }

        JsonWriter &open(char bracket)
        {
            separate();
            out_ << bracket;
            levels_.push_back({bracket == '{' ? '}' : ']', true});
            return *this;
        }

        JsonWriter &close(char bracket)
        {
            const bool empty = levels_.empty() || levels_.back().empty;
            if (!levels_.empty())
                levels_.pop_back();
            if (!empty)
                newline();
            out_ << bracket;
            if (levels_.empty())
                out_ << (indent_ > 0 ? "\n" : "");
            return *this;
        }

        // Before a value or key: a comma unless it is the first in its container, or nothing after a key.
        void separate()
        {
            if (afterKey_)
            {
                afterKey_ = false;
                return;
            }
            if (levels_.empty())
                return;
            if (!levels_.back().empty)
                out_ << ',';
            levels_.back().empty = false;
            newline();
        }

        void newline()
        {
            if (indent_ > 0)
                out_ << '\n' << std::string(levels_.size() * static_cast<std::size_t>(indent_), ' ');
        }

        void writeString(std::string_view text) { out_ << '"' << escape(text) << '"'; }
        void writeNumber(double number) { out_ << formatNumber(number); }

        std::ostream &out_;
        int indent_;
        std::vector<Level> levels_;
        bool afterKey_{false};
    };
}  // namespace burstar::cli
