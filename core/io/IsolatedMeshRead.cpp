#include "core/io/IsolatedMeshRead.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>

#include "core/Errors.h"

namespace evograsp::io {

namespace {

// What the child sends back through the pipe: a status byte, then either the mesh (counts,
// each followed by its vertex doubles or triangle ints) or the element and message of its
// LoadError.
constexpr unsigned char kMesh = 0;
constexpr unsigned char kError = 1;

void append(std::string& out, const void* data, std::size_t n) {
  out.append(static_cast<const char*>(data), n);
}
void appendCount(std::string& out, std::uint64_t n) {
  append(out, &n, sizeof n);
}
void appendText(std::string& out, const std::string& s) {
  appendCount(out, s.size());
  out += s;
}

std::string encodeMesh(const TriangleMesh& mesh) {
  std::string out(1, static_cast<char>(kMesh));
  appendCount(out, mesh.vertices.size());
  for (const auto& v : mesh.vertices) append(out, v.data(), 3 * sizeof(double));
  appendCount(out, mesh.triangles.size());
  for (const auto& t : mesh.triangles) append(out, t.data(), 3 * sizeof(int));
  return out;
}

std::string encodeError(const std::string& element, const std::string& message) {
  std::string out(1, static_cast<char>(kError));
  appendText(out, element);
  appendText(out, message);
  return out;
}

// Reads what encodeMesh / encodeError wrote, refusing anything short or inconsistent.
class Decoder {
 public:
  explicit Decoder(const std::string& data) : data_(data) {}
  bool take(void* out, std::size_t n) {
    if (data_.size() - at_ < n) return false;
    std::memcpy(out, data_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool count(std::uint64_t& n, std::size_t item_bytes) {
    return take(&n, sizeof n) && n <= (data_.size() - at_) / item_bytes;
  }
  bool text(std::string& s) {
    std::uint64_t n = 0;
    if (!count(n, 1)) return false;
    s = data_.substr(at_, n);
    at_ += n;
    return true;
  }
  bool done() const { return at_ == data_.size(); }

 private:
  const std::string& data_;
  std::size_t at_ = 0;
};

void writeAll(int fd, const std::string& data) {
  std::size_t at = 0;
  while (at < data.size()) {
    const ssize_t n = ::write(fd, data.data() + at, data.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    at += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void runChild(int fd, const std::function<TriangleMesh()>& read) {
  std::string reply;
  try {
    reply = encodeMesh(read());
  } catch (const LoadError& e) {
    reply = encodeError(e.element(), e.message());
  } catch (const std::exception& e) {
    reply = encodeError("", e.what());
  } catch (...) {
    reply = encodeError("", "unknown exception");
  }
  writeAll(fd, reply);
  // No exit handlers, no destructors: the child's copy of the parent's state is not its own.
  ::_exit(0);
}

// Everything the child writes, until it closes the pipe or the time limit passes.
bool readUntilClosed(int fd, std::string& out, std::chrono::steady_clock::time_point deadline) {
  char buffer[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

TriangleMesh readInChildProcess(const std::string& file, const std::string& reader_name,
                                const std::function<TriangleMesh()>& read,
                                std::chrono::milliseconds time_limit) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw LoadError(file, "", std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw LoadError(file, "",
                    std::string("cannot start a reader process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], read);
  }
  ::close(fds[1]);
  std::string reply;
  const bool finished =
      readUntilClosed(fds[0], reply, std::chrono::steady_clock::now() + time_limit);
  ::close(fds[0]);
  if (!finished) ::kill(pid, SIGKILL);
  const int status = waitFor(pid);

  if (!finished)
    throw LoadError(file, "",
                    reader_name + " did not finish reading the file within " +
                        std::to_string(time_limit.count()) + " ms; stopped");
  if (WIFSIGNALED(status))
    throw LoadError(file, "",
                    reader_name + " crashed reading the file (signal " +
                        std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status)) +
                        "); the file is malformed");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw LoadError(file, "",
                    reader_name + " failed reading the file (exit status " +
                        std::to_string(WEXITSTATUS(status)) + "); the file is malformed");

  Decoder in(reply);
  unsigned char kind = 0;
  if (in.take(&kind, 1) && kind == kError) {
    std::string element, message;
    if (in.text(element) && in.text(message) && in.done()) throw LoadError(file, element, message);
  } else if (kind == kMesh) {
    std::uint64_t vertices = 0, triangles = 0;
    TriangleMesh mesh;
    if (in.count(vertices, 3 * sizeof(double))) {
      mesh.vertices.resize(vertices);
      for (auto& v : mesh.vertices) in.take(v.data(), 3 * sizeof(double));
      if (in.count(triangles, 3 * sizeof(int))) {
        mesh.triangles.resize(triangles);
        for (auto& t : mesh.triangles) in.take(t.data(), 3 * sizeof(int));
        if (in.done()) return mesh;
      }
    }
  }
  throw LoadError(file, "",
                  reader_name + " ended without a complete answer; the file is malformed");
}

}  // namespace evograsp::io
