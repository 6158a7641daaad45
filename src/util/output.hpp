#pragma once
// Output files that are never destroyed or left half written.
#include <string>

namespace diskcert {

// Writes `text` to `path`, or throws io_error (exit code 6) naming path and the system's reason; it
// returns only once every byte was written and the file closed.  What happens depends on what path is:
// - nothing, or a regular file: the text goes to a new file in the same directory, which is then renamed
//   over path (a reader sees the old whole file or the new whole one, never half; a replaced file keeps
//   its permission bits).  On failure path is unchanged and the temporary file removed.
// - a symbolic link (also a chain of them, or one that leads nowhere yet): the same at the file it
//   finally leads to; the link itself stays.
// - a device, a FIFO or a socket: written in place (no rename, the node stays); a failed open, write or
//   close is an io_error (/dev/full: "No space left on device").  A FIFO waits for its reader.
// - a directory: io_error, nothing written.
void write_output_file(const std::string& path, const std::string& text);

// Makes `dir` an output folder before any work: creates it (and its parents) if missing, follows a
// symbolic link to it, and proves it writable by creating and removing a file in it.  io_error if dir
// exists and is not a directory (a device, a FIFO, a regular file), cannot be created, or is not writable.
void prepare_output_dir(const std::string& dir);

}  // namespace diskcert
