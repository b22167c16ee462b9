// Errors that the environment or the input can cause: a bad scene file, a missing model, no GL driver.
// Programming mistakes are asserted instead; only front ends decide to exit.
#pragma once

#include <stdexcept>
#include <string>

namespace speculum {

class Error : public std::runtime_error {
public:
    // file: the file at fault (may be empty); key: dotted path inside it (may be empty).
    Error(std::string file, std::string key, std::string reason)
        : std::runtime_error(format(file, key, reason)),
          file_(std::move(file)),
          key_(std::move(key)),
          reason_(std::move(reason)) {}

    const std::string& file() const { return file_; }
    const std::string& key() const { return key_; }
    const std::string& reason() const { return reason_; }

private:
    static std::string format(const std::string& file, const std::string& key,
                              const std::string& reason) {
        std::string message;
        if (!file.empty()) message += file + ": ";
        if (!key.empty()) message += key + ": ";
        return message + reason;
    }
    std::string file_, key_, reason_;
};

}  // namespace speculum
