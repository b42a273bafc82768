# paste extract: how the object is found in each photo (Canny edges, the largest outer
# contour, filled). Photos taken on a plain background of this colour.
background: white          # white, black or green; the object must not share it
blur_sigma: 1.5            # Gaussian blur before Canny, pixels
canny: [30, 90]            # low and high hysteresis thresholds
close_px: 3                # edges dilated this much to close gaps, the fill eroded back
min_area: 0.01             # a mask below this share of the photo is doubtful
max_area: 0.9              # and above this one
min_solidity: 0.75         # mask area over its convex hull's: below, the edges did not close
colour_tolerance: 40       # RGB distance within which a pixel has the background's colour
shared_colour_share: 0.25  # this share of the mask in the background's colour: doubtful
