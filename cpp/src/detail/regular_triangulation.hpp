// CGAL regular triangulation types with the input index as vertex info and
// the cell / face number as cell info; hidden points are not kept in cells
// (shapequery finds them from the vertex infos, see vertex_groups.hpp). The
// 3-D ones on RegularTraits (regular_traits.hpp: the weighted alpha test's
// predicates on a cheaper exact fallback than Epick's).
#pragma once

#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>

#include "detail/regular_traits.hpp"
#include "detail/triangulation.hpp"

namespace shapequery::detail {

using Regular2 = CGAL::Regular_triangulation_2<
    Kernel,
    CGAL::Triangulation_data_structure_2<
        CGAL::Triangulation_vertex_base_with_info_2<
            index_t, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>,
        CGAL::Triangulation_face_base_with_info_2<
            index_t, Kernel, CGAL::Regular_triangulation_face_base_2<Kernel>>>>;

template <class Concurrency>
using Regular3Of = CGAL::Regular_triangulation_3<
    RegularTraits,
    CGAL::Triangulation_data_structure_3<
        CGAL::Triangulation_vertex_base_with_info_3<
            index_t, Kernel, CGAL::Regular_triangulation_vertex_base_3<Kernel>>,
        CGAL::Triangulation_cell_base_with_info_3<
            index_t, Kernel,
            CGAL::Regular_triangulation_cell_base_3<
                Kernel, CGAL::Triangulation_cell_base_3<Kernel>, CGAL::Discard_hidden_points>>,
        Concurrency>>;

using Regular3 = Regular3Of<CGAL::Sequential_tag>;
using Regular3Parallel = Regular3Of<ParallelTag>;

}  // namespace shapequery::detail
