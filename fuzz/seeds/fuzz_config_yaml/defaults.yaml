# Lintel configuration (docs/config.md). Pass it back with --config FILE.

# Reading datasets
dataset:
  # s; largest timestamp gap when associating rgb, depth and poses (TUM's associate.py: 0.02)
  max_time_difference: 0.02
  # raw depth units per metre in TUM RGB-D sequences, unless camera.yaml gives one
  tum_depth_scale: 5000
  # raw depth units per metre in 3DMatch / 7-Scenes frame folders (millimetres)
  frame_folder_depth_scale: 1000
  # Hz; frame folders carry no timestamps: frame i is stamped i / fps
  frame_folder_fps: 30
  # raw depth units per metre of `lintel map --rgb --depth` when --intrinsics gives none (millimetres)
  pair_depth_scale: 1000
  # frames `lintel info` reads for depth statistics, spread evenly (0 = all)
  info_sample_frames: 100

# Per-keyframe points and planes
perception:
  # auto: semantic path when the dataset has labels, geometric path otherwise; required: error without labels; off: geometric path always
  labels: "auto"
  # use every n-th pixel in both directions before downsampling
  pixel_stride: 2
  # m; points nearer than this are dropped (range filter)
  min_range: 0.2
  # m; points farther than this are dropped (range filter)
  max_range: 4
  # m; voxel-grid downsampling of each semantic subset
  voxel_size: 0.04
  # m; RANSAC inlier threshold at the camera ...
  ransac_epsilon: 0.02
  # 1/m; ... growing with the square of the range r: epsilon + k r^2, as depth noise and disparity steps do (Kinect v1: 5 cm steps at 4 m)
  ransac_epsilon_per_m2: 0.004
  # RANSAC iterations at most (adaptive, 99% confidence)
  ransac_max_iterations: 200
  # downsampled points a wall or floor plane needs
  min_plane_points: 80
  # downsampled points a door plane needs
  min_door_points: 40
  # planes peeled off each semantic subset at most
  max_planes_per_class: 6
  # m; grid cell that splits a plane's inliers into separate clusters
  cluster_cell: 0.1
  # m; a cluster narrower than this in either direction is dropped (strips where a plane grazes others)
  min_cluster_extent: 0.3

# Walls, grounds and doors
mapping:
  # m; a frame becomes a keyframe after this much motion
  keyframe_translation: 0.1
  # deg; ... or after this much rotation
  keyframe_rotation_deg: 10
  # world up until the ground is seen: auto (from the data: the camera held upright, then the planes and the ground), or an axis +x -x +y -y +z -z that you know; only a given axis that the ground contradicts is warned about
  gravity_prior: "auto"
  # deg; walls and doors are planes within this of vertical, grounds within this of horizontal
  vertical_tolerance_deg: 15
  # deg; an observed plane joins a map wall within this angle ...
  wall_angle_deg: 10
  # m; ... and this distance (at the observation's centroid) ...
  wall_offset: 0.15
  # m; ... when its extent along the wall overlaps the wall's or leaves a gap narrower than this (a doorway or archway: up to 1.6 m); farther apart, collinear walls stay separate
  wall_gap: 1.7
  # m; a plane facing away from a wall's face and behind it by up to this is the wall's other face (real walls are 0.1-0.5 m thick), and a door leaf parallel to a wall seen from one side only, standing back from its face by up to this, is closed in it
  wall_max_thickness: 0.5
  # m; cell of the bounded-memory support grid of each wall, ground and door
  support_cell: 0.05
  # deg; a door is closed when its normal is within this of its wall's ...
  door_tau_theta_deg: 10
  # m; ... and its offset within this of the wall's (eq. 1)
  door_tau_d: 0.1
  # m; an observed door joins a map door on the same wall within this distance
  door_association_distance: 0.5
  # m; a door edge must lie this close to a wall plane, and along it within 0.3 m of the wall's extent (when no wall has it so, within wall_gap of its end: the stretch on the hinge's side unmapped), for the wall to host the door; a door with no reported host is not reported
  door_host_distance: 0.45
  # m; narrower doors are not reported
  door_min_width: 0.4
  # m; lower doors are not reported
  door_min_height: 1
  # keyframes that must observe a door before it is reported
  door_min_keyframes: 2
  # keyframes that must observe a wall before it is reported
  wall_min_keyframes: 3
  # deg; a wall more than this off the building's dominant directions (modulo a right angle) ...
  wall_off_axis_deg: 15
  # ... is reported only when this share of its extent has support ...
  wall_off_axis_min_fill: 0.5
  # m^2; ... and its extent is at least this large (planes fitted across several surfaces are off-axis and sparse)
  wall_off_axis_min_area: 1.5
  # m; a horizontal plane between this ...
  furniture_min_height: 0.4
  # m; ... and this height above a better-supported floor is the top of furniture, not a ground; a vertical plane ending below this height above its floor ...
  furniture_max_height: 1.3
  # m; ... within this distance in front of a taller parallel wall is the front of furniture (a cabinet, a counter), not a wall
  furniture_front_depth: 1
  # m; on the geometric path (no labels), the band just above a wall's top edge (and just below its bottom edge when that is more than 0.3 m above its floor) in which ...
  wall_top_band: 0.5
  # ... rays that went on past the wall's line to a surface beyond, over at least this share of the band along the wall's length, show that the plane ends there (the front or side of furniture) or floats (a desk panel, a wall cabinet): not a wall (labelled walls are trusted)
  wall_top_see_through: 0.1
  # m; on the geometric path, shorter vertical planes are not walls (posts, legs, the narrow sides of furniture)
  wall_min_length: 0.35
  # m; on the geometric path, a vertical plane ending below this height above its floor and at least 0.3 m below a wall it stands in front of (within furniture_front_depth) or abuts at right angles (when at most furniture_front_depth long) is the front or side of tall furniture (a shelf, a wardrobe)
  tall_furniture_max_height: 2.2
  # which cues find doors on the geometric path (no labels): both (a leaf recessed in its wall or of another colour, reported when a second cue agrees: its colour, recess, casing or handle), depth or colour (that cue alone finds and reports doors: the ablation), off
  door_cues: "both"
  # on the geometric path, name door a door-sized plane hinged at a wall at an angle (an open leaf; docs/doors.md). Off by default: on fresh simulated walks it added more false doors and passages than open doors (docs/benchmarks.md, "Doors without labels")
  door_open_leaves: false
  # m; a closed leaf stands back from its wall's face by at least this ...
  door_cue_min_recess: 0.02
  # m; ... and at most this (deeper is an opening or a niche behind the wall)
  door_cue_max_recess: 0.12
  # a leaf's colour differs from its wall's when their chromaticities (r, g of r+g+b = 1) are this far apart ...
  door_cue_chroma: 0.04
  # ... or one is this many times brighter than the other
  door_cue_brightness: 1.6
  # m; pixels farther than this are too noisy to show a recess of a few cm
  door_cue_max_range: 4
  # px; every stride-th pixel of each row and column; 0: from the focal length, a sample every 1.25 cm at 2 m (every 3rd pixel at 525 px), so that a 5 cm cell holds several samples out to door_cue_max_range
  door_cue_stride: 0
  # m; a door found by the cues is reported when it is this wide ...
  door_leaf_min_width: 0.6
  # m; ... at most this wide ...
  door_leaf_max_width: 1.3
  # m; ... this high ...
  door_leaf_min_height: 1.8
  # m; ... at most this high ...
  door_leaf_max_height: 2.5
  # m; ... and its bottom this close to the floor
  door_leaf_floor_gap: 0.15

# Passages: traversals, openings and their fusion (docs/passages.md)
passages:
  # m; d_max: a wall crossing counts when the camera is this close to the wall plane before and after it
  traversal_max_distance: 1
  # keyframes in a row that must stay on the far side before a crossing is believed (sliding window against a noisy pose)
  traversal_confirm_keyframes: 3
  # m; crossings of one wall closer than this along it are one passage
  traversal_merge_distance: 1
  # m; a crossing must lie within the wall's mapped extent, give or take this
  traversal_extent_margin: 0.05
  # m; a crossing must lie at least this high above the ground (and below the wall's top)
  traversal_min_height: 0.2
  # m; width of a passage known from traversals alone
  default_width: 1.5
  # m; height of a passage known from traversals alone
  default_height: 2
  # m; cell of each wall's ray-evidence grid (u along the wall, v up)
  evidence_cell: 0.05
  # every n-th pixel in both directions casts an evidence ray
  ray_pixel_stride: 4
  # m; rays meeting the wall plane nearer than this are ignored
  ray_min_range: 0.3
  # m; ... or farther than this
  ray_max_range: 4
  # deg; a ray with no depth counts as dark only when it meets the wall plane within this of its normal (depth sensors return nothing at grazing incidence, even from solid wall)
  dark_max_incidence_deg: 70
  # m; a depth within this of the wall's faces is solid support
  solid_margin: 0.08
  # m; a depth this far behind the wall's far face is see-through
  see_through_margin: 0.2
  # m; a depth this far in front of the wall's near face is an occluder (never an opening)
  occluded_margin: 0.15
  # see-through rays a cell needs before it can be part of an opening; also the direct rays (solid, see-through, dark) that outweigh any number of rays ending in front of the wall
  min_see_through_rays: 2
  # an opening cell has solid rays below this fraction of its solid + see-through rays
  tau_rho: 0.25
  # m; narrower openings are not passages
  opening_min_width: 0.6
  # m; wider openings are not passages
  opening_max_width: 2.5
  # m; lower openings are not passages
  opening_min_height: 1.8
  # m; a passage's bottom lies within this of the ground
  floor_contact: 0.3
  # m; an opening whose top rises this much from its sides to its middle is an archway
  arch_rise: 0.15
  # m; an opening whose bottom is this far above the ground is a window, never a passage
  window_min_sill: 0.3
  # m; smaller windows are not reported
  window_min_size: 0.3
  # an invalid opening whose border is at least this fraction unobserved or occluded is deferred, not rejected
  deferred_unknown_fraction: 0.3
  # m; a door this close (along the wall) to a crossing or opening makes it a doorway with the door's extent
  door_distance: 0.8

# Rooms and their connectivity (docs/topology.md)
rooms:
  # m; cell of the free-space grid on the ground
  cell: 0.1
  # m; walls are drawn at least this thick as barriers
  min_wall_thickness: 0.1
  # m; a gap up to this wide between two walls on one line is a barrier too (an opening there is a passage, whose cut it is anyway, or wall never seen); the widest opening that is a passage (passages.opening_max_width)
  bridge_gap: 2.5
  # m; the disc around each keyframe's camera is free space
  camera_radius: 0.3
  # m; a camera with no observed floor under its disc is joined to the nearest observed floor within this (it saw the floor ahead, not below)
  camera_floor_reach: 3
  # m; holes in the observed floor up to this size (under furniture) are closed
  close_radius: 0.3
  # m; rooms grow this far into unobserved cells, never across a barrier
  grow_distance: 0.3
  # m^2; smaller regions are not rooms
  min_room_area: 1.5
  # m; regions narrower than this (their minimum-area rectangle's short side) are not rooms: slivers between a wall and a stray plane, or floor seen past a wall's end
  min_room_width: 0.8
  # a room whose bounding rectangle is this elongated is a corridor
  corridor_aspect: 2.5
  # m; a passage's rooms are looked up this far either side of its wall
  side_probe: 0.6
  # m; room outlines are simplified to this tolerance
  polygon_tolerance: 0.1
  # m; a well-supported ground this far or more above a storey's floor starts a new storey (each is segmented on its own); nearer ones (a step, a landing) belong to it
  storey_min_height: 2

# The RGB-D tracker (docs/tracking.md)
tracking:
  # ORB features kept per frame, spread over a grid
  orb_features: 1000
  # ORB pyramid levels
  orb_levels: 4
  # scale between ORB pyramid levels
  orb_scale_factor: 1.2
  # FAST corner threshold, 8-bit levels (low: plaster and bare walls still give corners)
  orb_fast_threshold: 7
  # px; features are kept best-first per cell of this size, so that they cover the image
  grid_cell_px: 40
  # m; a feature or dense point nearer than this has no depth
  min_depth: 0.3
  # m; ... or farther than this
  max_depth: 6
  # a feature whose 3 x 3 depth neighbourhood spans more than this fraction of its depth sits on an edge and gets no depth
  depth_edge_ratio: 0.04
  # colour and depth are registered (TUM, SUN3D, the simulator); false (7-Scenes): no photometric term, and features weigh a hundredth, so that depth carries the pose
  colour_registered: true
  # px; a map point is searched this far around its predicted pixel (times the pyramid scale of the feature)
  match_window_px: 12
  # bits; largest descriptor distance of a match (of 256)
  match_max_hamming: 64
  # a match must be this much closer than the second best candidate
  match_ratio: 0.9
  # the local map holds the points seen by this many recent keyframes
  local_map_keyframes: 6
  # px; RANSAC inlier threshold of the PnP
  pnp_reprojection_px: 3
  # RANSAC iterations of the PnP
  pnp_iterations: 100
  # feature inliers the features need to count as tracked
  min_inliers: 15
  # Gauss-Newton iterations on features, photometric term and prior before ICP joins (ICP alone holds the pose where it starts along directions the geometry leaves free)
  refine_coarse_iterations: 10
  # Gauss-Newton iterations of the pose refinement with every term
  refine_iterations: 8
  # px; reprojection noise of a feature at pyramid level 0
  feature_sigma_px: 1
  # point-to-plane ICP uses every n-th pixel of the half-resolution depth
  dense_stride: 2
  # m; an ICP pair farther apart than this is no correspondence
  icp_max_distance: 0.1
  # weight of the ICP term against the features (its points are many and their errors correlated)
  icp_weight: 0.3
  # weight of the photometric term (0: off); it carries textured surfaces without corners, e.g. mottled plaster
  photometric_weight: 0.3
  # grey levels; noise of a photometric residual
  photometric_sigma: 6
  # grey levels per half-resolution pixel; weaker keyframe pixels are not used
  photometric_min_gradient: 2
  # keyframe pixels used per 8 x 8 cell of the half-resolution image, strongest gradient first
  photometric_per_cell: 2
  # m; depth noise sigma(z) = a + b z^2 ...
  depth_sigma_a: 0.0012
  # 1/m; ... (Kinect v1-like)
  depth_sigma_b: 0.0019
  # m; weak constant-velocity prior, which only decides directions that neither features nor geometry fix
  prior_translation_sigma: 0.02
  # deg; ... its rotation part
  prior_rotation_sigma_deg: 1.5
  # geometry counts as tracked when this fraction of the dense points has a correspondence, at the start and at the end
  dense_min_inlier_ratio: 0.3
  # ... and at least this many
  dense_min_points: 300
  # m; a new keyframe after this much motion since the last (the mapper's rule, mapping.keyframe_translation) ...
  keyframe_translation: 0.1
  # deg; ... or this much rotation (mapping.keyframe_rotation_deg) ...
  keyframe_rotation_deg: 10
  # ... or when fewer than this fraction of the last keyframe's dense points still overlap the view
  keyframe_min_tracked_ratio: 0.7
  # keyframes the local bundle adjustment moves (the oldest of them is held fixed)
  ba_window: 6
  # Levenberg-Marquardt iterations of a local bundle adjustment (0: no back end)
  ba_iterations: 10
  # run the bundle adjustment in a worker thread; the result is the same either way
  ba_async: true
  # scales the dense odometry factor between consecutive keyframes in the bundle adjustment
  odometry_information_scale: 1
  # the mapper's walls, grounds and doors join the bundle adjustment as plane landmarks (docs/tracking.md; lintel map --no-structure-factors for the ablation)
  structure_factors: true
  # the independent points a keyframe's plane fit counts for at most (its information)
  structure_max_points: 50
  # m; a plane fit's point noise is taken as at least this
  structure_min_sigma: 0.01
  # older keyframes (the first that saw it) that hold each plane of an adjustment in place
  structure_anchor_keyframes: 3
  # deg; sigma of a closed door's normal against its wall's (equation 1's tau_theta)
  door_angle_sigma_deg: 10
  # m; sigma of a closed door's offset against its wall's (equation 1's tau_d)
  door_offset_sigma: 0.1
  # lintel map on the tracker maps its keyframes again at the back end's refined poses when the walk ends, and writes the refined trajectory (the map follows the optimised poses)
  remap_refined: true
  # m/s; faster apparent motion is implausible (a jump)
  max_speed: 3
  # deg/s; ... or faster rotation
  max_angular_speed_deg: 360
  # keyframes (most similar thumbnails first) a relocalisation tries
  reloc_candidates: 3
  # PnP inliers a relocalisation needs
  reloc_min_inliers: 30
  # lost frames after which the tracker starts a new map segment at the last pose
  reinit_after_lost: 5
  # a frame with less valid depth than this fraction of its pixels is a frame without depth
  min_depth_fraction: 0.05
  # 8-bit levels; colour whose 99th percentile is below this is black
  black_max_level: 16
  # a frame whose depth differs from the map's by more than this factor (consistently) has its depth ignored
  depth_scale_tolerance: 1.5
  # warnings logged per bad-input kind; later events are only counted
  max_warnings_per_kind: 5

# Simulated camera
camera:
  # pixels
  width: 640
  # pixels
  height: 480
  # focal length, pixels
  fx: 525
  # focal length, pixels
  fy: 525
  # principal point, pixels
  cx: 319.5
  # principal point, pixels
  cy: 239.5
  # Hz; frames per second of the rendered walk
  fps: 30

# Simulated camera walks
walk:
  # s; length of the walk, 0 = the whole tour of the building
  duration: 0
  # m/s; cruise walking speed (0.3..1.0), reached after a 0.5 s ramp
  speed: 0.8
  # m above the floor (1.2..1.6), with a small walking bob
  camera_height: 1.4
  # deg/s; fastest turn in place
  turn_rate_deg: 90
  # deg; amplitude of the natural yaw sway
  yaw_sway_deg: 4
  # deg; amplitude of the pitch sway
  pitch_sway_deg: 3
  # deg; mean downward tilt, so the floor is in view
  pitch_down_deg: 8

# Simulated depth and colour noise (Kinect v1-like)
sensor:
  # all sensor terms on (false = exact depth, as --no-noise)
  enabled: true
  # m; axial noise sigma_z(z) = a + b (z - z0)^2
  axial_a: 0.0012
  # 1/m; see axial_a
  axial_b: 0.0019
  # m; see axial_a
  axial_z0: 0.4
  # px; lateral noise: each pixel reads depth from a neighbour this far (Gaussian)
  lateral_sigma_px: 0.8
  # m; projector-camera baseline for disparity quantisation
  baseline: 0.075
  # px; disparity quantisation step (Kinect: 1/8), 0 = off
  disparity_step_px: 0.125
  # m; no depth nearer than this
  min_depth: 0.4
  # m; no depth farther than this
  max_depth: 4.5
  # deg; no depth where the ray meets the surface more obliquely
  grazing_angle_deg: 75
  # m; a depth step to a neighbour larger than this marks a discontinuity
  edge_jump: 0.08
  # probability that a pixel on a depth discontinuity has no depth
  edge_dropout: 0.5
  # colour noise sigma, in 8-bit levels
  rgb_sigma: 3

# Simulated segmentation imperfection (off by default)
segmentation:
  # apply the imperfection model to the label images
  enabled: false
  # px; labels within this distance of a class boundary become other
  erosion_px: 2
  # random discs of a wrong class per frame
  blobs_per_frame: 2
  # px; mean radius of those discs
  blob_radius_px: 12
  # probability that a door is labelled wall in a frame
  door_miss_rate: 0.15
