//! `Refiner::estimate` predicts what `refine_uniform` makes, with the same arithmetic:
//! exact counts at every level of every osd-shape, and the budget's own byte figure.

use krpa_scheme::{Options, SchemeKind};
use krpa_subdiv::{LevelEstimate, Refiner, TopologyDescriptor};
use krpa_testkit::data;

#[test]
fn estimates_equal_the_refined_counts_on_every_osd_shape() {
    let mut checked = 0;
    for shape in data::osd_shapes().unwrap() {
        let soup = &shape.soup;
        let triangles = soup.face_sizes.iter().all(|&n| n == 3);
        for scheme in [SchemeKind::CatmullClark, SchemeKind::Loop] {
            if scheme == SchemeKind::Loop && !triangles {
                continue;
            }
            let d =
                TopologyDescriptor::new(soup.num_vertices(), &soup.face_sizes, &soup.face_indices);
            let Ok(mut r) = Refiner::new(scheme, Options::default(), &d) else {
                continue;
            };
            let predicted = r.estimate(3);
            assert_eq!(predicted.len(), 4, "{}", shape.name);
            r.refine_uniform(3).unwrap();
            for (l, e) in predicted.iter().enumerate() {
                let lv = r.level(l);
                let counts = LevelEstimate::of(
                    lv.num_vertices(),
                    lv.num_edges(),
                    lv.num_faces(),
                    lv.num_face_vertices(),
                );
                assert_eq!(*e, counts, "{} level {l}", shape.name);
            }
            // Once refined, the estimate reads the levels themselves.
            assert_eq!(r.estimate(3), predicted);
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn estimates_of_absurd_level_counts_return_at_once() {
    // Counts saturate and the list stops when a level repeats its parent.
    let d = TopologyDescriptor::new(4, &[4], &[0, 1, 2, 3]);
    let r = Refiner::new(SchemeKind::CatmullClark, Options::default(), &d).unwrap();
    let e = r.estimate(usize::MAX);
    assert!(e.len() < 100, "{}", e.len());
    assert_eq!(e.last().unwrap().bytes, usize::MAX);
    // Without faces nothing grows: two equal levels end the list.
    let d = TopologyDescriptor::new(5, &[], &[]);
    let r = Refiner::new(SchemeKind::Loop, Options::default(), &d).unwrap();
    let e = r.estimate(usize::MAX);
    assert_eq!(e.len(), 2);
    assert_eq!(e[1], LevelEstimate::of(5, 0, 0, 0));
}
