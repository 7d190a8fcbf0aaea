#include "touch/tuio/tuio_tracker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "touch/text.h"

namespace sticky::touch::tuio {

std::string TuioStats::summary() const {
  std::ostringstream s;
  s << "packets=" << packets << " messages=" << messages << " frames_committed=" << frames_committed
    << " frames=" << frames_emitted << " dropped=" << dropped() << " (malformed=" << dropped_malformed
    << " oversized=" << dropped_oversized << " unsupported=" << dropped_unsupported
    << " bad_args=" << dropped_bad_args << " unknown=" << dropped_unknown
    << " sender=" << dropped_sender << " late=" << dropped_late << " kernel=" << dropped_kernel
    << ") restarts=" << restarts
    << " timeouts=" << timeouts << " tilt_samples=" << tilt_samples << " senders=" << senders
    << " sources=" << sources << " senders_expired=" << senders_expired
    << " senders_evicted=" << senders_evicted << " sources_evicted=" << sources_evicted
    << " touches_evicted=" << touches_evicted;
  return s.str();
}

namespace {

bool inUnit(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

// Argument k as a finite number, or nullopt.
std::optional<double> num(const OscMessage& m, size_t k) {
  if (k >= m.args.size() || !m.args[k].isNumber()) return std::nullopt;
  const double x = m.args[k].number();
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

// Argument k as a session id: an integer given as int or integral float.
std::optional<std::int32_t> sessionId(const OscMessage& m, size_t k) {
  const auto x = num(m, k);
  if (!x || *x != std::floor(*x) || *x < INT32_MIN || *x > INT32_MAX) return std::nullopt;
  return static_cast<std::int32_t>(*x);
}

}  // namespace

TuioTracker::TuioTracker(const TuioSettings& settings)
    : settings_(settings), tilt_filter_(settings.tilt.alpha) {}

bool TuioTracker::mapPoint(double x, double y, double X, double Y, Touch& out) const {
  if (!inUnit(x) || !inUnit(y) || !(std::fabs(X) <= settings_.max_speed) ||
      !(std::fabs(Y) <= settings_.max_speed))
    return false;
  if (settings_.swap_uv) {
    std::swap(x, y);
    std::swap(X, Y);
  }
  if (settings_.flip_u) { x = 1.0 - x; X = -X; }
  if (settings_.flip_v) { y = 1.0 - y; Y = -Y; }
  out.u = x;
  out.v = y;
  out.du = X;
  out.dv = Y;
  return true;
}

TuioTracker::Sender& TuioTracker::touchSender(const std::string& addr, double t_s) {
  auto it = senders_.find(addr);
  if (it == senders_.end()) {
    if (senders_.size() >= settings_.max_senders && !senders_by_seen_.empty()) {
      // The least recently heard sender without touches, else the least recent one.
      auto victim = senders_by_seen_.begin();
      for (auto v = victim; v != senders_by_seen_.end(); ++v)
        if (!hasTouches(senders_.at(v->second))) {
          victim = v;
          break;
        }
      const std::string gone = victim->second;
      const std::size_t removed = removeSender(gone);
      ++stats_.senders_evicted;
      stats_.touches_evicted += removed;
      if (removed) publish(t_s);
    }
    it = senders_.emplace(addr, Sender{}).first;
  } else {
    senders_by_seen_.erase({it->second.last_seen_s, addr});
  }
  it->second.last_seen_s = t_s;
  senders_by_seen_.insert({t_s, addr});
  return it->second;
}

TuioTracker::SourceMap::iterator TuioTracker::touchSource(const std::string& addr, Sender& snd, double t_s) {
  const std::string key = addr + '\n' + snd.source_name;
  auto it = sources_.find(key);
  if (it == sources_.end()) {
    if (sources_.size() >= settings_.max_sources && !sources_.empty()) {
      // The least recently heard source, preferring one without touches.
      auto victim = sources_.end();
      for (auto v = sources_.begin(); v != sources_.end(); ++v) {
        if (victim == sources_.end()) {
          victim = v;
          continue;
        }
        const bool v_idle = v->second.touches.empty(), best_idle = victim->second.touches.empty();
        if ((v_idle && !best_idle) || (v_idle == best_idle && v->second.last_seen_s < victim->second.last_seen_s))
          victim = v;
      }
      const std::size_t removed = removeSource(victim);
      ++stats_.sources_evicted;
      stats_.touches_evicted += removed;
      if (removed) publish(t_s);
    }
    Source src;
    src.sender = addr;
    src.name = snd.source_name;
    it = sources_.emplace(key, std::move(src)).first;
    snd.source_keys.push_back(key);
  }
  it->second.last_seen_s = t_s;
  return it;
}

bool TuioTracker::hasTouches(const Sender& snd) const {
  for (const std::string& key : snd.source_keys) {
    const Source& src = sources_.at(key);
    if (!src.touches.empty() || !src.alive_no_pos.empty()) return true;
  }
  return false;
}

std::size_t TuioTracker::removeSource(SourceMap::iterator it) {
  const std::size_t n = it->second.touches.size();
  auto snd = senders_.find(it->second.sender);
  if (snd != senders_.end()) {
    auto& keys = snd->second.source_keys;
    keys.erase(std::remove(keys.begin(), keys.end(), it->first), keys.end());
  }
  sources_.erase(it);
  return n;
}

std::size_t TuioTracker::removeSender(const std::string& addr) {
  auto it = senders_.find(addr);
  if (it == senders_.end()) return 0;
  std::size_t n = 0;
  for (const std::string& key : it->second.source_keys) {
    auto src = sources_.find(key);
    if (src == sources_.end()) continue;
    n += src->second.touches.size();
    sources_.erase(src);
  }
  senders_by_seen_.erase({it->second.last_seen_s, addr});
  senders_.erase(it);
  return n;
}

void TuioTracker::updateGauges() {
  stats_.senders = senders_.size();
  stats_.sources = sources_.size();
}

void TuioTracker::handle(const std::string& sender, double t_s, const OscMessage& m) {
  t_s = std::max(t_s, now_s_);  // time never runs backwards inside the tracker
  expire(t_s);
  now_s_ = t_s;
  ++stats_.messages;
  Sender& snd = touchSender(sender, t_s);  // any traffic is a sign of life

  const bool cur = m.path == "/tuio/2Dcur";
  const bool blb = m.path == "/tuio/2Dblb";
  if (cur || blb) {
    if (m.args.empty() || !m.args[0].isString()) {
      ++stats_.dropped_bad_args;
    } else if (m.args[0].s == "source") {
      if (m.args.size() < 2 || !m.args[1].isString()) ++stats_.dropped_bad_args;
      else snd.source_name = text::sanitizeUtf8(m.args[1].s, settings_.max_source_name_bytes);
    } else {
      handleProfile(touchSource(sender, snd, t_s)->second, blb, m, t_s);
    }
  } else if (m.path == "/msaremote/accelerometer" || m.path == "/accxyz" || m.path == "/acxyz") {
    handleAccel(m, t_s);
  } else {
    ++stats_.dropped_unknown;
  }
  updateGauges();
}

void TuioTracker::handleProfile(Source& src, bool blob, const OscMessage& m, double t_s) {
  Profile& prof = blob ? src.blb : src.cur;
  const std::string& cmd = m.args[0].s;
  if (cmd == "alive") {
    if (m.args.size() - 1 > settings_.max_touches) {
      ++stats_.dropped_bad_args;
      return;
    }
    std::vector<std::int32_t> ids;
    ids.reserve(m.args.size() - 1);
    for (size_t k = 1; k < m.args.size(); ++k) {
      const auto id = sessionId(m, k);
      if (!id) {
        ++stats_.dropped_bad_args;
        return;
      }
      ids.push_back(*id);
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    prof.pending.alive = std::move(ids);
  } else if (cmd == "set") {
    const auto id = sessionId(m, 1);
    if (!id) {
      ++stats_.dropped_bad_args;
      return;
    }
    if (!blob) {  // set s x y X Y m [extra ignored]
      const auto x = num(m, 2), y = num(m, 3), X = num(m, 4), Y = num(m, 5), acc = num(m, 6);
      Touch t;
      if (!x || !y || !X || !Y || !acc || !mapPoint(*x, *y, *X, *Y, t)) {
        ++stats_.dropped_bad_args;
        return;
      }
      if (prof.pending.sets.size() >= settings_.max_touches && !prof.pending.sets.count(*id)) {
        ++stats_.dropped_bad_args;
        return;
      }
      prof.pending.sets[*id] = t;
    } else {  // set s x y a w h f X Y A m r
      std::optional<double> v[11];
      for (size_t k = 0; k < 11; ++k) v[k] = num(m, k + 2);
      for (size_t k = 0; k < 11; ++k)
        if (!v[k]) {
          ++stats_.dropped_bad_args;
          return;
        }
      Touch t;
      if (!mapPoint(*v[0], *v[1], *v[6], *v[7], t) || !inUnit(*v[3]) || !inUnit(*v[4]) ||
          !inUnit(*v[5])) {
        ++stats_.dropped_bad_args;
        return;
      }
      double w = *v[3], h = *v[4];
      // The width axis (cos a, sin a) in pad (u, v) under the same swap and flips as
      // the position. A swap also exchanges width and height (as before angles were
      // read): the width is then the raw height axis (-sin a, cos a), which the swap
      // turns into (cos a, -sin a), angle -a. Flip u: pi - a; flip v: -a.
      double a = std::isfinite(*v[2]) ? *v[2] : 0.0;
      if (settings_.swap_uv) std::swap(w, h), a = -a;
      if (settings_.flip_u) a = M_PI - a;
      if (settings_.flip_v) a = -a;
      if (prof.pending.blobs.size() >= settings_.max_touches && !prof.pending.blobs.count(*id)) {
        ++stats_.dropped_bad_args;
        return;
      }
      prof.pending.blobs[*id] = {*v[5], w, h, a};
    }
  } else if (cmd == "fseq") {
    const auto f = sessionId(m, 1);
    if (!f) {
      ++stats_.dropped_bad_args;
      return;
    }
    if (commit(src, blob, *f)) publish(t_s);
  } else {
    ++stats_.dropped_unknown;
  }
}

bool TuioTracker::commit(Source& src, bool blob, std::int32_t fseq) {
  Profile& prof = blob ? src.blb : src.cur;
  Pending pending = std::move(prof.pending);
  prof.pending = Pending{};
  const bool redundant = fseq == -1;
  if (!redundant && prof.last_fseq) {
    // Serial-number order: how far fseq is ahead of the last, modulo 2^32.
    const auto ahead = static_cast<std::int32_t>(static_cast<std::uint32_t>(fseq) -
                                                 static_cast<std::uint32_t>(*prof.last_fseq));
    if (ahead < 0) {
      if (-static_cast<std::int64_t>(ahead) > settings_.restart_jump) {
        ++stats_.restarts;
      } else {
        ++stats_.dropped_late;
        return false;
      }
    }
  }
  if (!redundant) prof.last_fseq = fseq;
  ++stats_.frames_committed;

  if (blob) {
    if (pending.alive) {
      std::map<std::int32_t, std::array<double, 4>> kept;
      for (std::int32_t id : *pending.alive) {
        auto it = src.blob_info.find(id);
        if (it != src.blob_info.end()) kept.insert(*it);
      }
      src.blob_info = std::move(kept);
    }
    for (const auto& [id, info] : pending.blobs)
      if (!pending.alive || std::binary_search(pending.alive->begin(), pending.alive->end(), id))
        src.blob_info[id] = info;
  } else {
    std::vector<std::int32_t> alive;
    if (pending.alive) {
      alive = *pending.alive;
    } else {  // no alive message: the live set is unchanged
      for (const auto& kv : src.touches) alive.push_back(kv.first);
      alive.insert(alive.end(), src.alive_no_pos.begin(), src.alive_no_pos.end());
      std::sort(alive.begin(), alive.end());
    }
    std::map<std::int32_t, Touch> next;
    std::vector<std::int32_t> no_pos;
    for (std::int32_t id : alive) {
      auto set = pending.sets.find(id);
      auto old = src.touches.find(id);
      if (old != src.touches.end()) {
        Touch t = old->second;
        if (set != pending.sets.end()) {
          t.u = set->second.u;
          t.v = set->second.v;
          t.du = set->second.du;
          t.dv = set->second.dv;
        }
        next[id] = t;
      } else if (set != pending.sets.end()) {
        Touch t = set->second;
        t.uid = next_uid_++;
        t.id = id;
        t.source = src.name.empty() ? src.sender : src.name;
        next[id] = t;
      } else {
        no_pos.push_back(id);
      }
    }
    src.touches = std::move(next);
    src.alive_no_pos = std::move(no_pos);
  }
  return true;
}

void TuioTracker::handleAccel(const OscMessage& m, double t_s) {
  const auto ax = num(m, 0), ay = num(m, 1), az = num(m, 2);
  if (!ax || !ay || !az) {
    ++stats_.dropped_bad_args;
    return;
  }
  const double pitch = pitchFromAccel(settings_.tilt, *ax, *ay, *az);
  if (!std::isfinite(pitch)) {
    ++stats_.dropped_bad_args;
    return;
  }
  ++stats_.tilt_samples;
  tilt_ = tilt_filter_.update(pitch);
  publish(t_s);
}

void TuioTracker::expire(double t_s) {
  if (!(settings_.touch_timeout_s > 0)) return;
  // Senders whose deadline (last_seen + timeout) has passed, in order of deadline.
  while (!senders_by_seen_.empty()) {
    const auto [seen, addr] = *senders_by_seen_.begin();
    const double when = seen + settings_.touch_timeout_s;
    if (when > t_s) break;
    const std::size_t removed = removeSender(addr);
    stats_.timeouts += removed;
    ++stats_.senders_expired;
    now_s_ = std::max(now_s_, when);
    if (removed) publish(when);
  }
  updateGauges();
}

void TuioTracker::publish(double t_s) {
  TouchFrame f;
  f.t_s = t_s;
  f.tilt_rad = tilt_;
  for (const auto& kv : sources_) {
    for (const auto& [id, touch] : kv.second.touches) {
      Touch t = touch;
      auto b = kv.second.blob_info.find(id);
      if (b != kv.second.blob_info.end()) {
        t.area = b->second[0];
        t.width = b->second[1];
        t.height = b->second[2];
        t.angle = b->second[3];
      }
      f.touches.push_back(std::move(t));
    }
  }
  std::sort(f.touches.begin(), f.touches.end(),
            [](const Touch& a, const Touch& b) { return a.uid < b.uid; });
  if (stats_.frames_emitted > 0 && f.sameState(current_)) return;
  if (stats_.frames_emitted == 0 && f.touches.empty() && !f.tilt_rad) return;
  current_ = f;
  out_.push_back(std::move(f));
  ++stats_.frames_emitted;
}

std::vector<TouchFrame> TuioTracker::takeFrames() {
  std::vector<TouchFrame> out;
  out.swap(out_);
  return out;
}

}  // namespace sticky::touch::tuio
