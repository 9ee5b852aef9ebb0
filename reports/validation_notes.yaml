# Explanations of the validation rows (results/tables/validation.csv) that the report flags: a
# number more than 5 % from the thesis, an effect direction that disagrees, or a value we could
# not compute. Each cause has a title, a text and selectors: a selector matches a row when every
# one of its fields (source, study, variant, item, quantity, unit, verdict) matches the row's
# column of that name (shell-style globs). The first cause with a matching selector explains the
# row; rows with no match fall to `default`. The report groups the rows by cause and prints the
# text as it is (escaped). Text containing "TODO" is shown highlighted: a hypothesis, not yet
# checked.
default:
  cause: Not explained case by case
  text: >-
    TODO: not explained case by case. Known causes that act everywhere: the unstated nominal load N0 (calibrated
    on one case only, so every other value is a prediction); the thesis's three fixed passes against our
    converged solution; the appendix program's departures from the printed equations (tyre-moment sign,
    front camber, rear D0 typo), shown separately in this chapter.
causes:
- cause: 'No sign to compare: the region or line does not occur'
  match:
  - unit: sign
    verdict: missing
  text: >-
    This region or line does not occur in our results, so it has no signs to compare; see the region-table
    items below for why the τ0 line and region II (and for Motorcycle 1 region III) are missing with the
    default options.
- cause: 'No τ0 direction to compare: a τ0 line is absent'
  match:
  - quantity: tau0_line
    verdict: missing
  text: >-
    'n/a (absent)' is a property of where the τ0 line lies, not a measured disagreement: the direction
    rule compares the two lines' speeds at the radii both cross (line_radii_m, else every grid radius
    both cross), and here one of the two τ0 lines is missing or they share no radius. With the default
    options the base's τ0 line exists only at large radius and high speed (see the τ0 row of its region
    table), and a small change of a parameter can move it out of the envelope. The thesis's τ0 line lies
    at low speed; see the region-table items below for why ours does not.
- cause: Region and line signs follow the τ0 question
  match:
  - unit: sign
  text: >-
    The signs of δ / τ / ξ in a region or on a line differ from the thesis's where our torque has the
    other sign: with the default options τ stays negative up to the δ0 line (see the τ0 item), so on δ0
    and in the regions next to it our τ < 0 where the thesis has τ > 0. With the appendix program's tyre-moment
    sign the thesis's sequence I, τ0, II, δ0, III returns (model options section), so the sign rows follow
    the τ0 question, not a separate cause.
- cause: The τ0 line is not the thesis's line
  match:
  - quantity: tau0_line
  text: >-
    With the default options our τ0 line lies at large radius and high speed, where the thesis's lies
    at 27-60 km/h (Table 4-4); the two are not the same line, so the direction it moves cannot be compared
    like for like. Where the low-speed τ0 line exists (appendix sign: 15-16 km/h for Grand King; exact
    geometry: 21-23 km/h) it is the one the thesis means.
- cause: Where the τ0 line lies (Tables 4-4, 4-6)
  match:
  - source: Table 4-[46]
    item: tau0
  text: >-
    With the default options (thesis geometry, printed equations) the steering torque stays negative below
    the δ0 line, so the thesis's low-speed τ0 line and region II are missing and region I reaches up to
    δ0. Either other model option brings them back: the appendix program's sign of the tyre-moment part
    τ_M (SPEC §7; τ0 at 15 km/h for Grand King, 23-25 km/h for Motorcycle 1) or the exact geometry (22
    / 38-40 km/h). The thesis's figures come from its appendix program, and the appendix sign lands where
    the thesis's τ0 line is for Grand King (Table 4-6: 17-25 km/h; ours with that sign 15-16 km/h); for
    Motorcycle 1 (Table 4-4: 27-60 km/h) it gives 22-25 km/h and the exact geometry 38-40 km/h. The net
    torque is a small difference of large parts (Chapter 9: the normal-force and lateral-force parts nearly
    cancel), so a few millimetres of placement or the sign of a 1-2 N m part decides whether τ0 exists
    at all; we report all three variants rather than pick one.
- cause: Region II (Tables 4-4, 4-6)
  match:
  - source: Table 4-[46]
    item: II
  text: >-
    Region II needs τ > 0 with δ > 0; with the default options the torque stays negative below the δ0
    line, so region II is empty. It appears with either other model option (see the τ0 item above and
    the model-options section).
- cause: Region I reaches to δ0 (Tables 4-4, 4-6)
  match:
  - source: Table 4-[46]
    item: I
  text: >-
    In the thesis region I ends at the τ0 line; with the default options τ stays negative up to the δ0
    line (see the τ0 item), so region I extends to δ0 and its speed and roll ranges differ. The low-speed
    corner (V min, roll min) depends on the grid: our grid starts at φ = 0, the thesis's tables at 0.1°.
- cause: Region III (Tables 4-4, 4-6)
  match:
  - source: Table 4-[46]
    item: III
  text: >-
    Region III (counter-steer, τ > 0) needs both δ < 0 and τ > 0; with the default options τ > 0 only
    appears near φ10 at large radius, so region III is small or absent and the rest of δ < 0 is I''. With
    the appendix sign or the exact geometry region III fills δ < 0 as in the thesis. Its lower speed bound
    is the δ0 line, which lies lower than the thesis's (next item).
- cause: 'The δ0 line lies lower: the front/rear slip balance'
  match:
  - source: Table 4-[46]
    item: delta0
  text: >-
    Our δ0 = ξ∞ line lies at about 41-44 km/h against the thesis's 58-85 (Grand King) and 72-85 km/h (Motorcycle
    1). δ = 0 where the rear slip exceeds the front slip by about p / R; since the slips grow with the
    lateral acceleration V²/R, the δ0 speed is V = sqrt(p g / k), independent of R (the line is horizontal
    in both works), with k the growth of λ_r - λ_f per g. Our k is about 0.09 rad/g; the thesis's line
    implies about 0.03 rad/g, a front/rear slip balance three times less oversteering. None of the appendix
    departures we can reproduce moves it (the thesis's-own-program table: 40-48 km/h); the cause is most
    likely in what the thesis does not print: its tyre sub-programs (MF, IC) and the nominal load(s) N0.
    Not explained.
- cause: Roll on a banked road is measured from the road normal
  match:
  - source: Table 5-9
    item: I'
    quantity: roll_*
  text: >-
    Roll convention: the thesis's I' range starts at negative roll (−10°), which only makes sense with
    roll measured from the vertical; following SPEC §3.5 we measure roll from the road normal, so our
    roll ranges on a banked road are offset by the bank angle.
- cause: Banked-road regions inherit the flat road's questions
  match:
  - source: Table 5-9
  text: >-
    The banked-road regions inherit the flat road's τ0 question (τ0, II, III, I''; see the Table 4-4/4-6
    items) and its low δ0 line; on top, our roll is measured from the road normal (SPEC §3.5), the thesis's
    apparently from the vertical, which offsets the roll ranges by the bank angle.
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
    our δ0 line lies lower than the thesis's (Table 4-4/4-6 δ0 item), the counter-steer part of the map
    is larger here and can reverse the mean.
- cause: The ξ∞ line moves by fractions of a km/h
  match:
  - quantity: xi_inf_line
  text: >-
    The ξ∞ (δ0) line is horizontal at V = sqrt(p g / k) (δ0 item above): it moves up when the wheelbase
    grows or the oversteer gradient k falls. Parameters that change k only slightly (r_r, r_f) move it
    by a fraction of a km/h, so the verdict can flip on the smallest difference of slip balance between
    our tyre data and the thesis's.
- cause: 'Sideways lean: a different rider model'
  match:
  - quantity: phi10
    variant: '*lean_*'
  text: >-
    The appendix program models a sideways lean as an extra roll of the whole rear frame's centre of mass
    with a larger height, psi2 = psi + pps2 and hr = sqrt(hr² + yr²): both lean directions raise hr, consistent
    with the thesis lowering φ10 both ways (18.7 / 21.3). We turn the rider's upper body rigidly about
    the hip (pivot and moving fraction are stated assumptions); leaning into the turn then lowers φ10
    (23.1) and leaning out raises it (25.7), and the speed at R = 30 m, 15° moves as the thesis's does
    (Fig 5-15). The thesis-program variant cannot reproduce the lean cases, since its lateral-offset model
    is not ours.
- cause: 'φ10: the rear slip limit, N0 and the appendix''s D0 typo'
  match:
  - quantity: phi10
  text: >-
    φ10 is the largest roll at R = 10 m before a tyre passes its slip limit; here the rear slip limit
    (4.3°) binds in every case. N0 is calibrated on Grand King only, so every other φ10 is a prediction.
    The appendix program inverts the rear Magic Formula with the front tyre's D0 (`Dyr/D0f`), which inflates
    the rear slip by about N_r/N_f: φ10 then falls with any rearward load shift. The thesis's-own-program
    table (this chapter) re-runs every variant that way, with N0 recalibrated on the same case. It moves
    the values toward the thesis's: GTR 18.0 (thesis 19.4; ours 23.4), wheelbase x1.2 / x0.8 19.6 / 32.1
    (thesis 21 / 29.2; ours 24.0 / 25.0), rider forward / back 26.6 / 22.1 (thesis 26.2 / 22.6; ours 24.6
    / 24.2); the EV and hybrids fall to about 15-16 (thesis 18-20; ours about 23). So the typo accounts
    for most of the φ10 gaps, not the physics; our values are the ones without it.
