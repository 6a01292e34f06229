"""Perception: plane fit, clustering, circle fit, layout matching, handle (numpy) and the head camera."""
import numpy as np
import pytest

from pr2_sim_bridge import perception as P


def _plane(n=2000, z=0.72, rng=None):
    rng = rng or np.random.default_rng(1)
    xy = rng.uniform([0.4, -0.6], [1.1, 0.6], (n, 2))
    return np.column_stack([xy, z + rng.normal(0, 0.001, n)])


def _ring(cx, cy, r, z, n=200, rng=None):
    rng = rng or np.random.default_rng(2)
    a = rng.uniform(0, 2 * np.pi, n)
    rr = r + rng.uniform(-0.01, 0.01, n)
    return np.column_stack([cx + rr * np.cos(a), cy + rr * np.sin(a), z + rng.uniform(-0.003, 0.003, n)])


def test_the_tray_is_found_by_its_lip_with_batter_piled_as_high_beside_it():
    rng = np.random.default_rng(3)
    sx, sy, lip_x, lip_len, top = 0.22, 0.30, -0.125, 0.03, 0.765
    centre = np.array([0.62, 0.42])
    lip = np.column_stack([rng.uniform(centre[0] + lip_x - lip_len / 2, centre[0] + lip_x + lip_len / 2, 300),
                           rng.uniform(centre[1] - sy / 2, centre[1] + sy / 2, 300), np.full(300, top)])
    # a scraped pile on the tray, just inside the lip, its top as high as the lip's
    pile = np.column_stack([rng.uniform(centre[0] - sx / 2, centre[0] - sx / 2 + 0.03, 200),
                            rng.uniform(centre[1] - 0.08, centre[1] + 0.02, 200), top + rng.uniform(-0.003, 0.003, 200)])
    for pts in (lip, np.vstack([lip, pile])):
        xy, n = P.refine_tray(pts, centre + [0.02, -0.02], (sx, sy), top, lip_x, lip_len)
        assert np.linalg.norm(xy - centre) < 0.004, (xy, n)
    # expected 4.5 cm beyond where it lies (pushed towards the robot): the first window cuts the lip's
    # near edge off; the window follows the estimate
    xy, n = P.refine_tray(lip, centre + [0.045, 0.0], (sx, sy), top, lip_x, lip_len)
    assert np.linalg.norm(xy - centre) < 0.004, (xy, n)
    with pytest.raises(ValueError):
        P.refine_tray(pile[:10], centre, (sx, sy), top, lip_x, lip_len)


def test_depth_round_trip():
    fx, fy, cx, cy = P.intrinsics(64, 48, 60.0)
    depth = np.full((48, 64), 1.5)
    pts, pix = P.depth_to_points(depth, fx, fy, cx, cy)
    assert pts.shape == (48 * 64, 3) and np.allclose(pts[:, 2], 1.5)
    assert P.linearize_depth(np.array([0.0]), 0.1, 4.0)[0] == pytest.approx(0.1)
    with pytest.raises(ValueError):
        P.depth_to_points(np.zeros(5), fx, fy, cx, cy)


def test_ransac_finds_the_table_plane():
    pts = np.vstack([_plane(), _ring(0.7, 0.0, 0.08, 0.78)])
    n, d, inl = P.ransac_plane(pts, normal_hint=np.array([0, 0, 1.0]))
    assert abs(abs(n[2]) - 1) < 1e-3 and abs(-d / n[2] - 0.72) < 0.002
    assert inl[:2000].mean() > 0.95 and inl[2000:].mean() < 0.05
    with pytest.raises(ValueError):
        P.ransac_plane(np.zeros((2, 3)))


def test_clusters_and_circle_fit():
    a, b = _ring(0.6, -0.2, 0.07, 0.78), _ring(0.6, 0.2, 0.07, 0.78)
    clusters = P.euclidean_clusters(np.vstack([a, b]), tolerance=0.02, min_size=20)
    assert len(clusters) == 2
    cx, cy, r = P.fit_circle(a[:, :2])
    assert abs(cx - 0.6) < 0.003 and abs(cy + 0.2) < 0.003 and abs(r - 0.07) < 0.005
    assert P.euclidean_clusters(np.zeros((0, 3))) == []


def test_segment_and_match_layout_with_gate():
    pts = np.vstack([_plane(), _ring(0.6, -0.2, 0.07, 0.78), _ring(0.8, 0.25, 0.07, 0.78)])
    res = P.segment_tabletop(pts)
    assert abs(res.table_z - 0.72) < 0.003 and len(res.clusters) == 2
    got = P.match_layout(res.clusters, {'butter': np.array([0.61, -0.21]), 'sugar': np.array([0.8, 0.24]),
                                        'ghost': np.array([1.0, -0.5])})
    assert set(got) == {'butter', 'sugar'}
    assert np.linalg.norm(got['butter'].centre_xy - [0.6, -0.2]) < 0.01
    centre, r, n = P.refine_round(res.points, got['sugar'].centre_xy, 0.08, 0.78)
    assert np.linalg.norm(centre - [0.8, 0.25]) < 0.005


def test_locate_handle_in_front_of_a_door():
    rng = np.random.default_rng(3)
    yz = rng.uniform([1.95, 0.75], [2.45, 1.05], (3000, 2))
    door = np.column_stack([np.full(3000, 0.54), yz])
    bar = np.column_stack([np.full(300, 0.50), rng.uniform(2.06, 2.34, 300), rng.uniform(0.955, 0.965, 300)])
    centre, info = P.locate_handle(np.vstack([door, bar]), [0.3, 1.9, 0.7], [0.6, 2.5, 1.1])
    assert np.linalg.norm(centre - [0.51, 2.2, 0.96]) < 0.01 and info['width_m'] > 0.2
    with pytest.raises(ValueError):
        P.locate_handle(door, [0.3, 1.9, 0.7], [0.6, 2.5, 1.1])


def test_head_camera_sees_the_bowls_within_a_centimetre():
    from pr2_sim_bridge.motion import Motion
    from pr2_sim_bridge.primitives import Primitives
    from pr2_sim_bridge.world import World
    w = World()
    try:
        prims = Primitives(w, Motion(w, use_planner=False))
        w.add_ingredient_bowl('butter', 0)
        w.add_ingredient_bowl('sugar', 1)
        cap = prims.cam.capture()
        assert cap['rgb'].shape == (w.cfg['camera']['height_px'], w.cfg['camera']['width_px'], 3)
        assert np.isfinite(cap['points_world']).all()
        errors = prims.perceive(['butter', 'sugar', 'mixing_bowl'])
        assert max(errors.values()) <= 0.01, errors
        assert w.objects['butter'].perceived_pose is not None
        bx, by = w.cfg['robot']['oven_base_xy']
        prims.m.drive_base(bx, by, 0.0)
        centre = prims.perceive_handle()
        assert np.linalg.norm(centre - w.handle_position()) <= 0.02
        assert prims.perception_errors['oven_handle'] <= 0.02
    finally:
        w.close()
