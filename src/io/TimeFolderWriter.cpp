#include "io/TimeFolderWriter.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;

std::string pidText() { return std::to_string(static_cast<long>(::getpid())); }

[[noreturn]] void failErrno(const std::string& what, const fs::path& p, int err) {
  throw FatalError(what + " '" + p.string() + "': " + std::strerror(err));
}

// Makes what was written to the file (or the names in the folder) durable.
void fsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) failErrno("Cannot open for fsync", p, errno);
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: the file system does not sync (e.g. some pipes)
    const int err = errno;
    ::close(fd);
    failErrno("Cannot fsync", p, err);
  }
  ::close(fd);
}

// fsync every file and folder below dir, then dir itself.
void fsyncTree(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory())
      fsyncTree(e.path());
    else if (e.is_regular_file())
      fsyncPath(e.path(), false);
  }
  fsyncPath(dir, true);
}

void writeAll(int fd, const fs::path& p, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, data, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      failErrno("Cannot write", p, err);
    }
    data += w;
    left -= static_cast<std::size_t>(w);
  }
}

// Writes and fsyncs one file (not atomically: the caller renames it or its folder).
void writeFileDurable(const fs::path& p, const std::string& content) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) failErrno("Cannot create", p, errno);
  writeAll(fd, p, content);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    failErrno("Cannot fsync", p, err);
  }
  if (::close(fd) != 0) failErrno("Cannot close", p, errno);
}

fs::path parentOf(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

// A relative path that stays inside the folder and does not replace the particle files.
void checkExtraName(const fs::path& timeDir, const std::string& rel) {
  const fs::path p(rel);
  bool ok = !rel.empty() && p.is_relative() && p.has_filename();
  for (const auto& part : p)
    if (part == ".." || part == ".") ok = false;
  if (p == "particles.h5" || p == "particles.xmf") ok = false;
  if (!ok)
    throw FatalError("Time folder '" + timeDir.string() + "': extra file name '" + rel +
                     "' is not allowed (must be relative, inside the folder, and not particles.h5/.xmf)");
}

// Puts the complete folder tmp in place of target (which may exist).
void replaceFolder(const fs::path& tmp, const fs::path& target, const std::string& name,
                   const fs::path& parent) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(tmp.c_str(), target.c_str()) == 0) {
      fsyncPath(parent, true);
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY)
      failErrno("Cannot rename '" + tmp.string() + "' to", target, errno);
    // Someone made the target meanwhile: replace it as below.
  }
  // One atomic step where the file system can: the names swap, tmp then holds the old folder.
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    fsyncPath(parent, true);
    fs::remove_all(tmp, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    failErrno("Cannot exchange '" + tmp.string() + "' with", target, errno);
  // Two renames; removeStaleTemporaries puts .old back if the writer dies between them.
  const fs::path old = parent / (".old." + name + "." + pidText());
  fs::remove_all(old, ec);
  if (::rename(target.c_str(), old.c_str()) != 0) failErrno("Cannot move aside", target, errno);
  if (::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::rename(old.c_str(), target.c_str());
    failErrno("Cannot rename '" + tmp.string() + "' to", target, err);
  }
  fsyncPath(parent, true);
  fs::remove_all(old, ec);
}

bool processRunning(long pid) {
  if (pid <= 0 || pid == static_cast<long>(::getpid())) return false;  // our own: left by an earlier run
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

struct Temporary {
  bool old = false;  // .old.<name>.<pid> rather than .tmp.<name>.<pid>
  std::string name;  // the target's name
  long pid = 0;
};

bool parseTemporary(const std::string& entry, Temporary& t) {
  const bool isTmp = entry.rfind(".tmp.", 0) == 0, isOld = entry.rfind(".old.", 0) == 0;
  if (!isTmp && !isOld) return false;
  const auto dot = entry.rfind('.');
  if (dot <= 4) return false;
  const std::string digits = entry.substr(dot + 1);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  t.old = isOld;
  t.name = entry.substr(5, dot - 5);
  t.pid = std::stol(digits);
  return !t.name.empty();
}

std::size_t clearFolder(const fs::path& dir) {
  std::size_t cleared = 0;
  std::error_code ec;
  std::vector<std::pair<fs::path, Temporary>> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    Temporary t;
    if (parseTemporary(it->path().filename().string(), t) && !processRunning(t.pid))
      found.emplace_back(it->path(), t);
  }
  // First the .old folders (they may be the only complete copy), then the .tmp ones.
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [path, t] : found) {
      if (t.old != (pass == 0)) continue;
      const fs::path target = dir / t.name;
      std::error_code ec2;
      if (t.old && !fs::exists(fs::symlink_status(target, ec2))) {
        if (::rename(path.c_str(), target.c_str()) != 0) failErrno("Cannot restore", target, errno);
      } else {
        fs::remove_all(path, ec2);
        if (ec2) throw FatalError("Cannot remove '" + path.string() + "': " + ec2.message());
      }
      ++cleared;
    }
  }
  if (cleared) fsyncPath(dir, true);
  return cleared;
}

}  // namespace

std::string readFileText(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FatalError("Cannot read " + file.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeFileAtomic(const fs::path& file, const std::string& content) {
  if (!file.has_filename()) throw FatalError("Cannot write '" + file.string() + "': not a file name");
  const fs::path parent = parentOf(file);
  fs::create_directories(parent);
  const fs::path tmp = parent / (".tmp." + file.filename().string() + "." + pidText());
  try {
    writeFileDurable(tmp, content);
    if (::rename(tmp.c_str(), file.c_str()) != 0)
      failErrno("Cannot rename '" + tmp.string() + "' to", file, errno);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fsyncPath(parent, true);
}

void writeTimeFolder(const fs::path& timeDirIn, const ParticleStore& ps, const TextFiles& extra) {
  fs::path timeDir = timeDirIn.lexically_normal();
  if (!timeDir.has_filename()) timeDir = timeDir.parent_path();
  const std::string name = timeDir.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw FatalError("Cannot write time folder '" + timeDirIn.string() + "': not a folder name");
  for (const auto& [rel, content] : extra) checkExtraName(timeDir, rel);

  const fs::path parent = parentOf(timeDir);
  fs::create_directories(parent);
  const fs::path tmp = parent / (".tmp." + name + "." + pidText());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw FatalError("Cannot create temporary folder '" + tmp.string() + "': " + ec.message());
  try {
    writeParticleFile(tmp / "particles.h5", ps);
    writeXdmf(tmp / "particles.xmf", "particles.h5", ps);
    for (const auto& [rel, content] : extra) {
      const fs::path p = tmp / rel;
      fs::create_directories(p.parent_path());
      writeFileDurable(p, content);
    }
    fsyncTree(tmp);
    fsyncPath(parent, true);
    replaceFolder(tmp, timeDir, name, parent);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

std::size_t removeStaleTemporaries(const fs::path& caseRoot) {
  std::size_t cleared = clearFolder(caseRoot);
  for (const fs::path& proc : CaseDirectory(caseRoot).processorDirs()) cleared += clearFolder(proc);
  std::error_code ec;
  if (fs::is_directory(caseRoot / "VTK", ec)) cleared += clearFolder(caseRoot / "VTK");
  return cleared;
}

}  // namespace sph
