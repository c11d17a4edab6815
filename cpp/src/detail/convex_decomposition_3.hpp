// CGAL::convex_decomposition_3 (CGAL 5.5.1, Convex_decomposition_3/include/CGAL/
// convex_decomposition_3.h) with a poll before each of its steps, so that Ctrl-C stops
// it: the function runs for seconds on meshes of a few dozen faces (a 72-face torus:
// 10-30 s), in one modifier of the Nef polyhedron per reflex edge and direction, and
// CGAL offers no hook. The steps are CGAL's, unchanged and in the same order.
//
// Copyright (c) 2005-2008 Max-Planck-Institute Saarbruecken (Germany).
// All rights reserved.
// This file is part of CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
// Author(s)     :  Peter Hachenberger <hachenberger@mpi-sb.mpg.de>
#pragma once

#include <CGAL/convex_decomposition_3.h>

#include <set>

namespace shapequery::detail {

/// CGAL::convex_decomposition_3(N), calling poll() (which may throw) before every
/// step that modifies N.
template <typename Nef_polyhedron, typename Poll>
void convex_decomposition_3(Nef_polyhedron& N, const Poll& poll)
{
  typedef typename Nef_polyhedron::SNC_structure  SNC_structure;
  typedef typename SNC_structure::Halfedge_handle Halfedge_handle;
  typedef typename Nef_polyhedron::Point_3            Point_3;
  typedef typename Nef_polyhedron::Vector_3           Vector_3;
  typedef typename Nef_polyhedron::Sphere_point   Sphere_point;
  typedef typename Nef_polyhedron::FT FT;

  typedef typename CGAL::Single_wall_creator<Nef_polyhedron>  Single_wall;
  typedef typename CGAL::YVertical_wall_builder<Nef_polyhedron> YVertical_wall_builder;
  typedef typename CGAL::Reflex_vertex_searcher<Nef_polyhedron>  Reflex_vertex_searcher;
  typedef typename CGAL::Ray_hit_generator2<Nef_polyhedron> Ray_hit2;
  typedef typename CGAL::External_structure_builder<Nef_polyhedron> External_structure_builder;
  typedef typename CGAL::SFace_separator<Nef_polyhedron> SFace_separator;

  typedef CGAL::Compare_halfedges_in_reflex_edge_sorter<Halfedge_handle, std::less<Point_3> >
          Less_edges;
  typedef CGAL::Compare_halfedges_in_reflex_edge_sorter<Halfedge_handle, std::greater<Point_3> >
          Greater_edges;

  typedef typename std::multiset<Halfedge_handle, Less_edges> Negatively_sorted_set;
  typedef typename std::multiset<Halfedge_handle, Greater_edges> Positively_sorted_set;
  typedef typename Positively_sorted_set::const_iterator  Positive_reflex_edge_iterator;
  typedef typename Negatively_sorted_set::const_iterator  Negative_reflex_edge_iterator;

  typedef typename CGAL::Reflex_edge_searcher<Nef_polyhedron, Positively_sorted_set, Negatively_sorted_set>
          Reflex_edge_searcher;

  typedef typename CGAL::Edge_sorter<Nef_polyhedron, std::less<FT>, Negatively_sorted_set> Edge_sorter;
  typedef typename CGAL::Edge_sorter<Nef_polyhedron, std::greater<FT>, Positively_sorted_set> Edge_sorter2;

  External_structure_builder esb;
  SFace_separator sf_sep;
  poll();
  N.delegate(sf_sep,false, false);

  Reflex_edge_searcher res(Sphere_point(1,0,0));
  poll();
  N.delegate(res,false,false);

  Edge_sorter es(res.get_negative_redges());
  poll();
  N.delegate(es);

  Negative_reflex_edge_iterator nrei;
  for(nrei=res.negative_redges_begin(); nrei!=res.negative_redges_end(); ++nrei) {
    Halfedge_handle e = (*nrei);

    Single_wall W(e,Vector_3(-1,0,0));
    if(!W.need_to_create_wall()) continue;

    Reflex_vertex_searcher rvs(Sphere_point(1,0,0));
    if(rvs.need_to_shoot(e, true)) {
      Ray_hit2 rh2a(Vector_3(-1,0,0), e->source());
      poll();
      N.delegate(rh2a);
    }
    if(rvs.need_to_shoot(e->twin(), true)) {
      Ray_hit2 rh2a(Vector_3(-1,0,0), e->twin()->source());
      poll();
      N.delegate(rh2a);
    }
  }

  // int i=0;
  for(nrei=res.negative_redges_begin(); nrei!=res.negative_redges_end(); ++nrei) {
    Halfedge_handle e = (*nrei);
    if(e->point().hx() > 0)
      e = e->twin();
    Single_wall W(e,Vector_3(-1,0,0));
    if(!W.need_to_create_wall()) continue;
    poll();
    N.delegate(W);
  }

  poll();

  N.delegate(esb);
  poll();
  N.delegate(res, false, false);

  CGAL_assertion(N.is_valid(0,0));

  Reflex_edge_searcher& res2 = res;

  Edge_sorter2 es2(res2.get_positive_redges());
  poll();
  N.delegate(es2);

  Positive_reflex_edge_iterator prei;
  for(prei=res2.positive_redges_begin(); prei!=res2.positive_redges_end(); ++prei) {
    Halfedge_handle e = (*prei);

    CGAL_assertion(e->source()->point() >
                   e->twin()->source()->point());
    Single_wall W(e,Vector_3(1,0,0));
    if(!W.need_to_create_wall()) continue;

    Reflex_vertex_searcher rvs(Sphere_point(1,0,0));
    if(rvs.need_to_shoot(e, false)) {
      Ray_hit2 rh2a(Vector_3(1,0,0), e->source());
      poll();
      N.delegate(rh2a);
    }
    if(rvs.need_to_shoot(e->twin(), false)) {
      Ray_hit2 rh2a(Vector_3(1,0,0), e->twin()->source());
      poll();
      N.delegate(rh2a);
    }
  }

  // i=0;
  for(prei=res2.positive_redges_begin(); prei!=res2.positive_redges_end(); ++prei) {
    Halfedge_handle e = (*prei);
    Single_wall W(e,Vector_3(1,0,0));
    if(!W.need_to_create_wall()) continue;
    poll();
    N.delegate(W);
  }

  poll();

  N.delegate(esb);
  CGAL_assertion(N.is_valid(0,0));

  YVertical_wall_builder Y;
  poll();
  N.delegate(Y,false,false);

  poll();

  N.delegate(esb);

  CGAL_assertion_code(typename Nef_polyhedron::SHalfedge_const_iterator cse);
  CGAL_assertion_code(CGAL_forall_shalfedges(cse, N)
    if(cse->incident_sface()->mark())
      CGAL_assertion(!CGAL::is_reflex_sedge_in_any_direction<Nef_polyhedron>(cse)));
}

}  // namespace shapequery::detail
