// Writing a finished file to the path a user gave, without ever destroying what the path names:
// regular files are replaced atomically, symbolic links are written through, devices and FIFOs
// are written in place, and anything else is refused.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace speculum {

// What a user-given output path turns out to be once its symbolic links are followed.
struct OutputPath {
    enum class Kind {
        File,    // a regular file, or nothing yet: replaced by rename(2) from a sibling temporary
        Stream,  // a character device, a FIFO, or /dev/stdout whatever it is: written in place
    };
    std::string given;     // as the user wrote it, for messages
    std::string resolved;  // after following every symbolic link
    Kind kind = Kind::File;
};

// Follows `path`'s symbolic links and checks that the result can be written: its directory
// exists and is writable, and it is a regular file, a character device, a FIFO or nothing yet.
// Throws speculum::Error(path, "", reason) otherwise (a directory, a block device, a socket, a
// dangling directory, a link loop, an empty path). Writes nothing.
OutputPath resolveOutputPath(const std::string& path);

// Writes `bytes` to `path` (see OutputPath) completely or not at all: a failure leaves no
// temporary file and the previous contents of a regular file untouched. Throws speculum::Error.
void writeOutputFile(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace speculum
