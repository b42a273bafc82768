# The parallel-jaw gripper (metres), about a Franka Hand: what grasp estimation checks
# against the occupancy and what planning sweeps along a path.
# Tool frame: z along the approach (palm -> fingertips), x the closing axis, y along the jaws.
max_opening: 0.080          # widest gap between the finger pads
finger:
  width: 0.020              # along the jaws
  thickness: 0.010          # along the closing axis
  length: 0.050             # along the approach
palm:
  width: 0.080              # along the closing axis
  depth: 0.030              # along the jaws
  height: 0.030             # along the approach
approach_clearance: 0.050   # free space needed behind the palm for the straight approach
jaws_max_tilt_deg: 40       # steepest lean of the jaws from straight down, where no top-down grasp is free; 0: top-down only
max_push_force: 60.0        # N: a sweep stops where the pile pushes back harder (a guarded move)
drag_force: 15.0            # N: a drag presses the closed fingertips on an object's top this hard
suction:                    # a suction cup in front of the closed jaws, for what they cannot span
  diameter: 0.030           # lip diameter; 0 for a hand without one
  reach: 0.020              # lip in front of the closed fingertips
  flatness: 0.0015          # most the surface may leave the lip's plane and still seal
  max_tilt_deg: 60          # steepest approach from straight down, along the face's normal
  lip_sectors: 12           # sealed when every sector of the lip lies on the surface
