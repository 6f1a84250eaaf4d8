#pragma once
// The studio's one policy for loading a model (the predict view's network, the suggestion network, a
// detector): the file is read in a worker thread, never on the UI thread; the newest request wins (what an
// older one loads is dropped when it arrives); the result is handed over on the UI thread. Destroying the
// loader drops what is still loading (the worker holds only its own copies and finishes on its own).

#include <functional>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QtConcurrent>

#include "core/util/result.h"

namespace ogsgg {

class BackgroundLoader : public QObject {
 public:
  explicit BackgroundLoader(QObject* parent = nullptr) : QObject(parent) {}

  /** Runs `work` in a worker; `done` gets its result on this object's thread unless a newer load() or
   *  cancel() came first. */
  template <class T>
  void load(std::function<Result<T>()> work, std::function<void(Result<T>)> done) {
    const int generation = ++m_generation;
    ++m_running;
    using Held = std::shared_ptr<Result<T>>;  // (a Result has no empty state for QFuture to default to)
    auto* watcher = new QFutureWatcher<Held>(this);
    connect(watcher, &QFutureWatcher<Held>::finished, this, [this, watcher, generation, done = std::move(done)] {
      Held result = watcher->result();
      watcher->deleteLater();
      --m_running;
      if (generation == m_generation) done(std::move(*result));
    });
    watcher->setFuture(QtConcurrent::run([work = std::move(work)] { return std::make_shared<Result<T>>(work()); }));
  }
  /** What is loading now is dropped when it arrives. */
  void cancel() { ++m_generation; }
  bool isLoading() const { return m_running > 0; }

 private:
  int m_generation = 0;
  int m_running = 0;
};

}  // namespace ogsgg
