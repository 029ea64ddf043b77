# First-generation ("standard") da Vinci surgeon console, the console the thesis' retrofit
# tracker was built for (thesis 3.2, 4.1, 4.4). Read by sim/console/stereo_viewer.h.
# Frames: console frame origin midway between the nominal eye rotation centres, +x subject's
# right, +y down, +z forward (towards the screens); millimetres unless a key says otherwise.
name: da_vinci_standard

# Thesis 4.4: "two 14 inch Barco M2 cathode ray tube monitors with display dimensions of
# 11.2 inches wide and 8.4 inches high. The surgeon's eyes are approximately 18 inches from
# the display" -- the basis of eq 4.1. We model each monitor as the virtual image the eye
# sees through the viewer optics, with exactly these dimensions and distance, so that the
# simulator's geometry and the thesis' degree conversion agree.
viewing_distance_mm: 457.2   # 18 in (eq 4.1)

screen:
  width_mm: 284.48           # 11.2 in
  height_mm: 213.36          # 8.4 in
  # The thesis does not state the display resolution. 640x480 matches the 4:3 monitor and the
  # standard-definition video of the first-generation endoscope; it gives 57.1 px/in, i.e.
  # 17.95 px per degree at the screen centre. (Tables 4.1/4.2 imply 13.5-16.7 px/deg when the
  # mean pixel error is divided by the mean degree error; no standard resolution reproduces
  # that, so we keep 640x480 and report both units from the same geometry.)
  resolution_px: [640, 480]

# Where each eye's screen is, in the console frame. Both virtual screens are centred on the
# midline at the viewing distance, i.e. the viewer is converged at 457.2 mm: content drawn at
# the same pixel on both screens (zero disparity) fuses at that distance, and each eye
# converges by atan((ipd/2) / 457.2), about 3.9 deg. tilt_deg [yaw, pitch] rotates a screen
# about its centre (0: facing the viewer, normal along +z).
screens:
  left:
    center_xy_console_mm: [0.0, 0.0]
    tilt_deg: [0.0, 0.0]
  right:
    center_xy_console_mm: [0.0, 0.0]
    tilt_deg: [0.0, 0.0]

headrest:
  # Design eye positions: adult mean interpupillary distance (about 63 mm, Dodgson 2004).
  # A participant whose IPD differs sits with each eye (ipd - 63)/2 mm off nominal.
  interpupillary_distance_mm: 63.0
  # The foam forehead rest lets the head slip a few mm; the most compliant direction is
  # along z (pressing into / backing off the foam), i.e. towards / away from the cameras.
  slip_limit_mm: [4.0, 4.0, 6.0]
