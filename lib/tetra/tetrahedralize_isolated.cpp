// run_isolated(): a tet mesher (TetGen, Mesh_3) in a forked child process. The child computes the
// TetMesh and streams it back through a pipe; an hexsweep::Error it throws is
// sent back and rethrown here; if it dies (TetGen's assert() aborts, or it
// calls exit()), the parent reports an InputError with the last line TetGen
// printed. Fork keeps the parent's memory copy-on-write, so nothing is copied
// in; the child is single-threaded (TetGen does not use TBB).
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/error.h"
#include "tetra/isolated.h"

namespace hexsweep {
namespace {

bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= size_t(w);
  }
  return true;
}

template <class M>
bool write_matrix(int fd, const M& m) {
  const long long dims[2] = {(long long)m.rows(), (long long)m.cols()};
  return write_all(fd, dims, sizeof dims) &&
         write_all(fd, m.data(), sizeof(typename M::Scalar) * size_t(m.rows()) * size_t(m.cols()));
}

struct Reader {
  const std::string& buf;
  size_t pos = 0;
  bool ok = true;
  void read(void* out, size_t n) {
    if (!ok || pos + n > buf.size()) {
      ok = false;
      return;
    }
    std::memcpy(out, buf.data() + pos, n);
    pos += n;
  }
  template <class M>
  void matrix(M& m) {
    long long dims[2] = {0, 0};
    read(dims, sizeof dims);
    if (!ok || dims[0] < 0 || dims[1] < 0 || (M::ColsAtCompileTime > 0 && dims[1] != M::ColsAtCompileTime)) {
      ok = false;
      return;
    }
    m.resize(Eigen::Index(dims[0]), Eigen::Index(dims[1]));
    read(m.data(), sizeof(typename M::Scalar) * size_t(dims[0]) * size_t(dims[1]));
  }
};

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace

TetMesh run_isolated(const std::function<TetMesh()>& work, const std::string& mesher,
                     const Deadline& deadline) {
  int fds[2];
  if (::pipe(fds) != 0) return work();
  char err_path[] = "/tmp/hexsweep-tetgen-XXXXXX";
  const int err_fd = ::mkstemp(err_path);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {  // no process to spare: run here, unprotected
    ::close(fds[0]);
    ::close(fds[1]);
    if (err_fd >= 0) {
      ::close(err_fd);
      ::unlink(err_path);
    }
    return work();
  }
  if (pid == 0) {
    ::close(fds[0]);
    if (err_fd >= 0) {
      ::dup2(err_fd, STDOUT_FILENO);  // TetGen's messages go to stdout and stderr
      ::dup2(err_fd, STDERR_FILENO);
    }
    const int out = fds[1];
    char status = 0;
    // The error record the parent reads: status 1, exit code, message.
    auto send_error = [&](int code, const std::string& what) {
      status = 1;
      const long long len = (long long)what.size();
      write_all(out, &status, 1);
      write_all(out, &code, sizeof code);
      write_all(out, &len, sizeof len);
      write_all(out, what.data(), what.size());
      std::fflush(nullptr);
      ::_exit(0);
    };
    try {
      const TetMesh m = work();
      bool ok = write_all(out, &status, 1) && write_matrix(out, m.V) && write_matrix(out, m.T) &&
                write_matrix(out, m.boundary_faces) && write_matrix(out, m.boundary_face_triangle) &&
                write_matrix(out, m.vertex_surface_triangle) && write_matrix(out, m.input_vertex);
      std::fflush(nullptr);
      ::_exit(ok ? 0 : 3);
    } catch (const Error& e) {
      send_error(int(e.code()), e.what());
    } catch (const std::exception& e) {  // CGAL's failed preconditions, bad_alloc
      send_error(int(ExitCode::internal_error), mesher + ": " + e.what());
    } catch (...) {
      std::fflush(nullptr);
      ::_exit(4);
    }
  }
  ::close(fds[1]);
  const auto started = std::chrono::steady_clock::now();
  std::string buf;
  bool timed_out = false;
  {
    char chunk[1 << 16];
    while (true) {
      if (deadline.set()) {
        // Wait for data at most until the deadline (poll's milliseconds, rounded up).
        pollfd pfd{fds[0], POLLIN, 0};
        const double left = deadline.remaining();
        const int ms = left <= 0 ? 0 : int(std::min(std::ceil(left * 1000), 1e9));
        const int ready = ::poll(&pfd, 1, ms);
        if (ready < 0 && errno == EINTR) continue;
        if (ready == 0) {
          timed_out = true;
          break;
        }
      }
      const ssize_t r = ::read(fds[0], chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      buf.append(chunk, size_t(r));
    }
    ::close(fds[0]);
  }
  if (timed_out) ::kill(pid, SIGKILL);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    if (err_fd >= 0) {
      ::close(err_fd);
      ::unlink(err_path);
    }
    std::ostringstream msg;
    msg << mesher << " was stopped after "
        << std::lround(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count())
        << " s (its share of the " << deadline.limit() << " s time limit)";
    throw TimeLimitError(msg.str());
  }
  std::string tetgen_said;
  if (err_fd >= 0) {
    ::close(err_fd);
    tetgen_said = last_line(err_path);
    ::unlink(err_path);
  }
  Reader rd{buf};
  char status = 2;
  rd.read(&status, 1);
  if (rd.ok && status == 1) {
    int code = 0;
    long long len = 0;
    rd.read(&code, sizeof code);
    rd.read(&len, sizeof len);
    std::string what(rd.ok && len >= 0 && size_t(len) <= buf.size() ? size_t(len) : 0, '\0');
    rd.read(what.data(), what.size());
    if (rd.ok) throw Error(ExitCode(code), what);
  }
  if (rd.ok && status == 0 && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0) {
    TetMesh m;
    rd.matrix(m.V);
    rd.matrix(m.T);
    rd.matrix(m.boundary_faces);
    rd.matrix(m.boundary_face_triangle);
    rd.matrix(m.vertex_surface_triangle);
    rd.matrix(m.input_vertex);
    if (rd.ok && rd.pos == buf.size()) return m;
    throw InternalError("tetrahedralize: the " + mesher + " process sent a damaged result");
  }
  std::ostringstream msg;
  msg << mesher << " failed on this surface";
  if (WIFSIGNALED(wstatus)) msg << " (it stopped with signal " << WTERMSIG(wstatus) << ")";
  else if (WIFEXITED(wstatus)) msg << " (it exited with status " << WEXITSTATUS(wstatus) << ")";
  if (!tetgen_said.empty()) {
    // An assert message names the mesher's source file; keep the part after it.
    const size_t at = tetgen_said.find("Assertion");
    msg << ": " << (at != std::string::npos ? tetgen_said.substr(at) : tetgen_said);
  }
  msg << "; nearly touching or very thin parts can cause this: try another --tet-size or repair the surface";
  throw Error(ExitCode::bad_input, msg.str());
}

}  // namespace hexsweep
