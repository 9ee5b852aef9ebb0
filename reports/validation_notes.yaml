# Explanations of the validation rows (results/tables/validation.csv) that the report flags: a
# number more than 5 % from the thesis, an effect direction that disagrees, or a value we could
# not compute. Each cause has a title, a text and selectors: a selector matches a row when every
# one of its fields (source, study, variant, item, quantity, unit, verdict) matches the row's
# column of that name (shell-style globs). The first cause with a matching selector explains the
# row; rows with no match fall to `default`. The report groups the rows by cause and prints the
# text as it is (escaped). A cause's `open` is what it leaves unsettled: the report prints it
# highlighted beside the cause and again under "Open questions" at the end of the chapter.
default:
  cause: Not explained case by case
  text: >-
    Known causes that act everywhere: the unstated nominal load N0 (calibrated
    on one case only, so every other value is a prediction); the thesis's three fixed passes against our
    converged solution; the appendix program's departures from the printed equations (tyre-moment sign,
    front camber, rear D0 typo), shown separately in this chapter.
  open: >-
    Which of these causes moves each such row has not been worked out row by row.
causes:
- cause: A region that does not occur here
  match:
  - verdict: missing
    source: Table 5-9
  text: >-
    This region does not occur in our results, so it has no signs or ranges to compare. On the banked
    road region I″ (δ < 0 held with τ < 0) needs the torque to stay negative past the δ0 line; with the
    default model the torque changes sign below δ0 (the τ0 line), so the states beyond δ0 are region III
    instead.
- cause: Roll on a banked road is measured from the road normal
  match:
  - source: Table 5-9
    quantity: roll_*
  text: >-
    Roll convention: following Fig. 5-17 of the thesis we measure roll on a banked road from the road
    normal; from the vertical every roll would be larger by the bank angle. Which convention the thesis's
    table uses is computed row by row under "Settled by computation" below; the lower ends sit on the
    region boundaries, the δ0 and τ0 lines of the flat road.
- cause: 'The δ0 line lies lower: the front/rear slip balance'
  match:
  - source: Table 4-[46]
    item: delta0
  - source: Table 4-[46]
    item: III
    quantity: '*_min'
  - source: Table 4-[46]
    item: II
    quantity: V_max
  - source: Table 5-9
    item: delta0
  - source: Table 5-9
    item: III
  text: >-
    Our δ0 = ξ∞ line lies well below the thesis's (compare the δ0 rows of the region tables). δ = 0 where
    the rear slip exceeds the front slip by about p / R; since the slips grow with the lateral acceleration
    V²/R, the δ0 speed is V = sqrt(p g / k), independent of R (the line is horizontal in both works),
    with k the growth of λ_r − λ_f per g. The thesis's line implies a k about three times smaller, a front/rear
    slip balance much less oversteering. None of the appendix departures we can reproduce moves it (the
    thesis's-own-program table lands near ours); the cause is most likely in what the thesis does not
    print: its tyre sub-programs (MF, IC) and the nominal load(s) N0. The ends of region II (upper speed)
    and region III (lower speed, radius and roll) sit on this line and move with it. Not explained.
- cause: 'Grid ends: where our grid starts and the thesis''s tables start'
  match:
  - source: Table 4-[46]
    item: I
    quantity: V_min
  - source: Table 4-[46]
    item: I
    quantity: roll_min
  - source: Table 4-[46]
    item: tau0
    quantity: roll_min
  - source: Table 4-[46]
    item: tau0
    quantity: R_min
  - source: Table 4-[46]
    item: II
    quantity: R_min
  - source: Table 4-[46]
    item: II
    quantity: roll_min
  text: >-
    The low-speed and low-roll ends of region I and the τ0 line depend on the grid: our grid starts at
    φ = 0 and R_c = 5 m, the thesis's tables at φ = 0.1° and round their speeds; near R_c = 5–10 m and
    φ < 2° a few grid states decide the minimum. These ends are properties of the grid, not of the model.
- cause: Where the τ0 line lies (Tables 4-4, 4-6)
  match:
  - source: Table 4-[46]
    item: tau0
  - source: Table 4-[46]
    item: I
  - source: Table 4-[46]
    item: II
  text: >-
    With the default model (exact geometry, printed equations) the thesis's sequence of regions I, τ0,
    II, δ0, III appears for both machines with the published signs. For Grand King our τ0 line lies inside
    the thesis's 17–25 km/h band, narrower than it; for Motorcycle 1 it lies in the upper part of the
    thesis's 27–60 km/h. The net torque is a small difference of large parts (Chapter 9: the normal-force
    and lateral-force parts nearly cancel), so a few millimetres of placement or a 1–2 N m part moves
    the line; with thesis geometry and printed equations it disappears altogether (model-options section).
    Region I ends at the τ0 line, so its upper speed and roll follow it.
    The upper roll ends are compared one by one under "Settled by computation" below.
- cause: Banked-road regions inherit the flat road's questions
  match:
  - source: Table 5-9
  text: >-
    The banked-road regions inherit the flat road's low δ0 line and the position of its τ0 line (see the
    items above); the signs 'mixed' on the δ0 and ξ1 lines and in I′ mean the torque changes sign along
    them here. Each roll end is compared under both roll conventions under "Settled by computation"
    below.
- cause: 'Torque direction: a mean over the whole map'
  match:
  - quantity: torque
  text: >-
    The torque direction is the sign of the mean change over all shared valid states, where the small
    negative torques of region I dominate. A heavier front (m_f) raises the gravity part (disaligning)
    and the centripetal part (aligning) together and the net sign of the change then depends on where
    it is averaged; the thesis judged at its chart's contour levels. For the EV and hybrids it also depends
    on our assumed engine, footboard and trunk positions (config).
- cause: 'Ratio direction: a mean of 1/ξ over the whole map'
  match:
  - quantity: ratio
  text: >-
    The ratio direction is the mean change of 1/ξ over all shared valid states: the high-speed counter-steer
    states (ξ < 0) weigh as much as the over-steer ones, while the thesis read it off its charts. Since
    our δ0 line lies lower than the thesis's (δ0 item), the counter-steer part of the map is larger here
    and can reverse the mean.
- cause: The ξ∞ and τ0 lines move by fractions of a km/h
  match:
  - quantity: xi_inf_line
  - quantity: tau0_line
  text: >-
    A line's direction compares its speed at the radii of line_radii_m. Parameters that change the slip
    balance or the torque only slightly (r_r, r_f, m_f, lean) move the δ0 (ξ∞) line by a fraction of a
    km/h and the τ0 line by about 1 km/h, so the verdict can flip on the smallest difference between our
    tyre data and the thesis's.
    For the wheelbase (Table 4-7) every direction is opposite to the thesis's; each disagreeing line
    direction is computed again under the thesis's own program under "Settled by computation" below.
- cause: 'Sideways lean: a different rider model'
  match:
  - quantity: phi10
    variant: '*lean_*'
  - quantity: speed
    variant: '*lean_*'
  text: >-
    The appendix program models a sideways lean as an extra roll of the whole rear frame's centre of mass
    with a larger height, psi2 = psi + pps2 and hr = sqrt(hr² + yr²): both lean directions raise hr, consistent
    with the thesis lowering φ10 both ways (18.7 / 21.3). We turn the rider's upper body rigidly about
    the hip (pivot and moving fraction are stated assumptions); and the φ10 and speed of each lean case
    follow from that pivot (posture table). The thesis-program variant cannot reproduce the lean cases,
    since its lateral-offset model is not ours.
- cause: 'φ10: the rear slip limit, N0 and the appendix''s D0 typo'
  match:
  - quantity: phi10
  text: >-
    φ10 is the largest roll at R = 10 m before a tyre passes its slip limit; here the rear slip limit
    (4.3°) binds in every case. N0 is calibrated on Grand King only, so every other φ10 is a prediction.
    The appendix program inverts the rear Magic Formula with the front tyre's D0 (`Dyr/D0f`), which inflates
    the rear slip by about N_r/N_f: φ10 then falls with any rearward load shift. The thesis's-own-program
    table of this chapter re-runs every variant that way, with N0 recalibrated on the same case, and moves
    GTR, the wheelbase cases, the EV and hybrids and the pitched rider toward the thesis's values: the
    typo accounts for most of the φ10 gaps, not the physics; our values are the ones without it.
