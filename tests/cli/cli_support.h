#pragma once
// Running the real fpisim executable from a command-line test.

#include <csignal>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <nlohmann/json.hpp>

struct Result {
  int exitCode = -1;
  QString out, err;
};

// The environment of every run: no display, no platform plugin chosen, so the headless
// paths must manage on their own; an English locale (and no LANGUAGE), so that the
// program's language (which follows the system's) is English on any machine unless a test
// asks for --lang.
inline QProcessEnvironment cleanEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("LC_ALL", "C.UTF-8");
  env.remove("LANGUAGE");  // in Qt's choice of the language, LANGUAGE outranks LC_ALL=C.UTF-8
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  env.remove("QT_QPA_PLATFORM");
  return env;
}

// Runs fpisim in a clean environment, bounded by a timeout.
inline Result fpisim(const QStringList& args, const QString& workDir = {}, int timeoutMs = 120000,
              const QProcessEnvironment& env = cleanEnvironment()) {
  QProcess p;
  p.setProcessEnvironment(env);
  if (!workDir.isEmpty()) p.setWorkingDirectory(workDir);
  p.start(FPISIM_PATH, args);
  Result r;
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

inline QString readText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

inline nlohmann::json readJson(const QString& path) { return nlohmann::json::parse(readText(path).toStdString()); }

// fpisim in the background, for the tests that signal a run: its stderr is read as it
// arrives; finish() sends a signal and returns the exit status (-1: no end, -2: crashed).
struct Background {
  QProcess process;
  QString err;
  explicit Background(const QStringList& args) {
    process.setProcessEnvironment(cleanEnvironment());
    process.start(FPISIM_PATH, args);
  }
  ~Background() {
    if (process.state() != QProcess::NotRunning) {
      process.kill();
      process.waitForFinished();
    }
  }
  QStringList lines() const { return err.split('\n', Qt::SkipEmptyParts); }
  // Reads stderr until `done` holds (true) or the run ends or the time is up (false).
  template <class Done>
  bool readUntil(Done done, int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (!done() && timer.elapsed() < timeoutMs && process.state() != QProcess::NotRunning) {
      process.waitForReadyRead(100);
      err += QString::fromUtf8(process.readAllStandardError());
    }
    return done();
  }
  // Once stderr holds `count` whole lines.
  bool waitForLines(int count, int timeoutMs = 60000) {
    return readUntil([&] { return err.count('\n') >= count; }, timeoutMs);
  }
  // Once a whole line of stderr starts with `prefix`.
  bool waitFor(const QString& prefix, int timeoutMs = 60000) {
    return readUntil(
        [&] {
          if (!err.endsWith('\n')) return false;
          for (const QString& line : lines())
            if (line.startsWith(prefix)) return true;
          return false;
        },
        timeoutMs);
  }
  int finish(int signal) {
    ::kill(static_cast<pid_t>(process.processId()), signal);
    if (!process.waitForFinished(60000)) return -1;
    err += QString::fromUtf8(process.readAllStandardError());
    return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  }
};
