# The motion planner (metres, seconds, radians). World frame: z up, bin floor at z = 0.
# Poses are world_T_tcp: {position: [x, y, z], quaternion: [w, x, y, z]}; [0, 1, 0, 0] is
# the gripper pointing straight down (tool z = world -z).
planner: RRTConnect          # any geometric planner OMPL ships, by class name
time_limit: 1.0              # per free motion
padding: 0.004               # grows the gripper's boxes in free motions
contact_padding: 0.001       # on the straight approach, the lift and the sweep
check_resolution: 0.002      # longest unchecked step of any point of the gripper
seed: 1                      # the sampling planner's seed: the same seed, the same path
lift_height: 0.25            # tool centre this high after a lift, and above a sweep
speeds: {linear: 0.25, angular: 1.0, contact: 0.05}
simplify: true               # shortcuts between the planner's waypoints
straight_first: true         # try the straight line before sampling
grasp_candidates: 5          # feasible grasps tried, best first, before giving up
home: {position: [0.0, 0.0, 0.45], quaternion: [0, 1, 0, 0]}
drop_off: {position: [0.35, 0.0, 0.30], quaternion: [0, 1, 0, 0]}
benchmark_planners: [RRTConnect, PRM, KPIECE1, BiTRRT]
