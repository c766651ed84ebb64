// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_ORIENT_VOLUMES_H
#define CGAL_SWEEP_INTERNAL_ORIENT_VOLUMES_H

// Second job of build_faceted_brep(): the volumes of a B-rep whose surfaces, curves and loops are
// built (internal/brep_topology.h), each surface oriented out of or into each volume it bounds.
// A volume that is not closed or not orientable, or that has a defective surface, gets a defect
// (Faceted_brep::Volume::defects) and is left to the caller; errors of the input's structure
// (a surface listed twice, claimed by three volumes, overlapping volumes) are fatal.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/internal/union_find.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

class Volume_orienter
{
  typedef Faceted_brep::Point_3 Point_3;
  typedef Faceted_brep::Defect_kind Defect_kind;

public:
  Volume_orienter(Faceted_brep& brep, const std::vector<std::pair<int, std::vector<int>>>& input_volumes)
    : out(brep), input(input_volumes)
  {}

  void run()
  {
    const Index ns = out.surfaces.size();
    std::vector<std::pair<int, std::vector<Index>>> vols = input.empty() ? connected_volumes() : listed_volumes();
    // signed volume contribution of each surface, about the model's centroid
    double cx = 0, cy = 0, cz = 0;
    for(const Point_3& p : out.points) { cx += p.x(); cy += p.y(); cz += p.z(); }
    const double np = double(out.points.size());
    const Point_3 o(cx / np, cy / np, cz / np);
    sv.assign(ns, 0.);
    for(Index t = 0; t < out.triangles.size(); ++t) {
      const auto& tr = out.triangles[t];
      sv[out.triangle_surface[t]] +=
          CGAL::determinant(out.points[tr[0]] - o, out.points[tr[1]] - o, out.points[tr[2]] - o) / 6.;
    }
    uses.assign(out.curves.size(), {});
    for(std::size_t i = 0; i < vols.size(); ++i) orient(vols[i].first, vols[i].second);
    check_shared_surfaces();
  }

private:
  Faceted_brep& out;
  const std::vector<std::pair<int, std::vector<int>>>& input;
  std::vector<std::pair<Index, std::string>> missing;  // (volume position, message) of listed surfaces without triangles
  std::vector<double> sv;
  struct Use
  {
    Index surface;
    bool reversed;
  };
  std::vector<std::vector<Use>> uses;  // curve -> uses in the current volume

  [[noreturn]] void fail(const std::string& what) const { throw Input_error(what, out.source_name); }
  std::string sid(Index s) const { return std::to_string(out.surfaces[s].id); }
  std::string cid(Index c) const { return std::to_string(out.curves[c].id); }

  // One volume per connected set of surfaces: through shared curves, and through shared nodes for
  // defective surfaces (which lie on no curve).
  std::vector<std::pair<int, std::vector<Index>>> connected_volumes()
  {
    const Index ns = out.surfaces.size();
    Union_find components(ns);
    auto find = [&](Index x) { return components.find(x); };
    auto unite = [&](Index a, Index b) { components.unite(a, b); };
    for(const Faceted_brep::Curve& c : out.curves)
      for(std::size_t i = 1; i < c.surfaces.size(); ++i) unite(c.surfaces[0], c.surfaces[i]);
    bool any_defective = false;
    for(const Faceted_brep::Surface& s : out.surfaces) any_defective = any_defective || s.defective;
    if(any_defective) {
      std::vector<Index> owner(out.points.size(), invalid_index);
      for(Index t = 0; t < out.triangles.size(); ++t) {
        const Index s = out.triangle_surface[t];
        for(Node_index n : out.triangles[t]) {
          if(owner[n] == invalid_index) owner[n] = s;
          else if(out.surfaces[s].defective || out.surfaces[owner[n]].defective) unite(s, owner[n]);
        }
      }
    }
    std::map<Index, std::vector<Index>> comp;
    for(Index s = 0; s < ns; ++s) comp[find(s)].push_back(s);
    std::vector<std::pair<int, std::vector<Index>>> vols;
    int id = 1;
    for(auto& c : comp) vols.emplace_back(id++, std::move(c.second));
    return vols;
  }

  std::vector<std::pair<int, std::vector<Index>>> listed_volumes()
  {
    std::vector<std::pair<int, std::vector<Index>>> vols;
    std::vector<int> claims(out.surfaces.size(), 0);
    for(const auto& v : input) {
      std::vector<Index> list;
      for(int id : v.second) {
        Index s = out.surface_index(id);
        if(s == invalid_index) {
          // gmsh leaves a surface without triangles when it fails to mesh it: a defect of the volume
          missing.emplace_back(vols.size(), "volume " + std::to_string(v.first) + ": surface " + std::to_string(id) +
                                                 " has no triangles (it was not meshed); re-mesh finer");
          continue;
        }
        if(std::find(list.begin(), list.end(), s) != list.end())
          fail("volume " + std::to_string(v.first) + " lists surface " + std::to_string(id) + " twice");
        if(++claims[s] > 2)
          fail("surface " + std::to_string(id) + " is claimed by more than two volumes (volume " +
               std::to_string(v.first) + " is the third)");
        list.push_back(s);
      }
      vols.emplace_back(v.first, std::move(list));
    }
    return vols;
  }

  void volume_defect(Faceted_brep::Volume& vol, Defect_kind kind, const std::string& what)
  {
    Faceted_brep::Defect d;
    d.kind = kind;
    d.volume = out.volumes.size();
    d.message = what;
    vol.defects.push_back(out.defects.size());
    out.defects.push_back(std::move(d));
  }

  void orient(int vid, const std::vector<Index>& surfaces)
  {
    Faceted_brep::Volume vol;
    vol.id = vid;
    // the surfaces' own defects come first: they are the cause of any failure below
    for(Index d = 0; d < out.defects.size(); ++d) {
      const Faceted_brep::Defect& df = out.defects[d];
      if(!df.repaired() && df.surface != invalid_index &&
         std::find(surfaces.begin(), surfaces.end(), df.surface) != surfaces.end())
        vol.defects.push_back(d);
    }
    for(const auto& m : missing)
      if(m.first == out.volumes.size()) volume_defect(vol, Defect_kind::MISSING_TRIANGLES, m.second);
    const bool known_bad = !vol.defects.empty();
    std::string problem;
    Defect_kind problem_kind = Defect_kind::OPEN_VOLUME;
    auto report = [&](Defect_kind k, const std::string& what) {
      if(problem.empty()) {
        problem = what;
        problem_kind = k;
      }
    };
    std::vector<Index> touched;
    for(Index s : surfaces)
      for(const auto& loop : out.surfaces[s].loops)
        for(const auto& u : loop.uses) {
          if(uses[u.curve].empty()) touched.push_back(u.curve);
          uses[u.curve].push_back(Use{s, u.reversed});
        }
    std::sort(touched.begin(), touched.end());
    for(Index c : touched) {
      const auto& us = uses[c];
      if(us.size() == 1)
        report(Defect_kind::OPEN_VOLUME, "volume " + std::to_string(vid) + " is not closed: curve " + cid(c) +
                                             " bounds only surface " + sid(us[0].surface) + " of it");
      else if(us.size() > 2) {
        std::string list;
        for(const Use& u : us) list += (list.empty() ? "" : ", ") + sid(u.surface);
        report(Defect_kind::NON_MANIFOLD_VOLUME, "volume " + std::to_string(vid) + " is not a 2-manifold: curve " +
                                                     cid(c) + " bounds " + std::to_string(us.size()) +
                                                     " of its surfaces (" + list + ")");
      }
    }
    // orient by a breadth-first pass over the curves shared by two surfaces of the volume
    std::unordered_map<Index, int> orient, comp_of;
    std::vector<double> comp_volume;
    for(Index s0 : surfaces) {
      if(orient.count(s0)) continue;
      int comp = int(comp_volume.size());
      comp_volume.push_back(0.);
      std::vector<Index> queue{s0};
      orient[s0] = 1;
      comp_of[s0] = comp;
      for(std::size_t qi = 0; qi < queue.size(); ++qi) {
        Index s = queue[qi];
        for(const auto& loop : out.surfaces[s].loops)
          for(const auto& u : loop.uses) {
            const auto& us = uses[u.curve];
            if(us.size() != 2) continue;
            const Use& other = (us[0].surface == s) ? us[1] : us[0];
            if(other.surface == s) continue;
            // orientations are consistent when the two uses run in opposite directions
            int want = orient[s] * ((u.reversed == other.reversed) ? -1 : 1);
            auto it = orient.find(other.surface);
            if(it == orient.end()) {
              orient[other.surface] = want;
              comp_of[other.surface] = comp;
              queue.push_back(other.surface);
            } else if(it->second != want)
              report(Defect_kind::VOLUME_NOT_ORIENTABLE, "volume " + std::to_string(vid) + " is not orientable: surfaces " +
                                                             sid(s) + " and " + sid(other.surface) +
                                                             " disagree along curve " + cid(u.curve));
          }
      }
    }
    for(Index s : surfaces) comp_volume[std::size_t(comp_of[s])] += orient[s] * sv[s];
    // the component of largest enclosed volume is the outer shell; the others are voids
    std::size_t outer = 0;
    for(std::size_t c = 1; c < comp_volume.size(); ++c)
      if(std::abs(comp_volume[c]) > std::abs(comp_volume[outer])) outer = c;
    for(Index s : surfaces) {
      int c = comp_of[s];
      double cv = comp_volume[std::size_t(c)];
      int sign = ((std::size_t(c) == outer) == (cv > 0)) ? 1 : -1;
      vol.surfaces.push_back(Faceted_brep::Volume_surface{s, orient[s] * sign});
    }
    if(comp_volume.empty() || comp_volume[outer] == 0.)
      report(Defect_kind::VOLUME_NOT_ORIENTABLE, "volume " + std::to_string(vid) + " encloses no volume");
    if(!problem.empty() && !known_bad) volume_defect(vol, problem_kind, problem);
    for(Index c : touched) uses[c].clear();
    out.volumes.push_back(std::move(vol));
  }

  // a surface shared by two valid volumes must face out of one and into the other
  void check_shared_surfaces()
  {
    std::vector<std::pair<Index, int>> seen(out.surfaces.size(), {invalid_index, 0});
    for(Index v = 0; v < out.volumes.size(); ++v) {
      if(!out.volumes[v].defects.empty()) continue;
      for(const auto& vs : out.volumes[v].surfaces) {
        auto& sn = seen[vs.surface];
        if(sn.first == invalid_index) sn = {v, vs.orientation};
        else if(sn.second == vs.orientation)
          fail("volumes " + std::to_string(out.volumes[sn.first].id) + " and " + std::to_string(out.volumes[v].id) +
               " overlap: both lie on the same side of their shared surface " + sid(vs.surface));
      }
    }
  }
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
