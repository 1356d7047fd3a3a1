// A third-party reader that crashes, aborts or hangs runs in a child process, so the caller
// gets a LoadError naming the file instead of losing its process.
#include "core/io/IsolatedMeshRead.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>

#include "core/Errors.h"

namespace evograsp::io {
namespace {

using std::chrono::milliseconds;

LoadError childError(const std::function<TriangleMesh()>& read, milliseconds limit) {
  try {
    readInChildProcess("broken.stl", "assimp", read, limit);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError";
  return LoadError("", "", "");
}

TEST(IsolatedMeshRead, TheMeshComesBackExactly) {
  TriangleMesh mesh;
  mesh.vertices = {{0.1, -2.5, 1e-300}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const TriangleMesh back = readInChildProcess(
      "ok.stl", "assimp", [&] { return mesh; }, milliseconds(10000));
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
}

TEST(IsolatedMeshRead, ALoadErrorComesBackAsItWas) {
  const LoadError e = childError(
      []() -> TriangleMesh { throw LoadError("x", "face", "bad index"); }, milliseconds(10000));
  EXPECT_EQ(e.file(), "broken.stl");
  EXPECT_EQ(e.element(), "face");
  EXPECT_EQ(e.message(), "bad index");
}

TEST(IsolatedMeshRead, ACrashBecomesAnError) {
  for (int signal : {SIGSEGV, SIGABRT}) {
    const LoadError e = childError(
        [signal]() -> TriangleMesh {
          ::raise(signal);
          std::_Exit(3);
        },
        milliseconds(10000));
    EXPECT_EQ(e.file(), "broken.stl");
    // Under ASan the child reports the SEGV and exits instead of dying of the signal.
    EXPECT_TRUE(e.message().find("assimp crashed") != std::string::npos ||
                e.message().find("assimp failed") != std::string::npos)
        << e.what();
  }
}

TEST(IsolatedMeshRead, AHangIsStoppedAtTheTimeLimit) {
  const LoadError e = childError(
      []() -> TriangleMesh {
        for (;;) ::pause();
      },
      milliseconds(300));
  EXPECT_NE(e.message().find("within 300 ms"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace evograsp::io
