# Explanations of the validation rows (results/tables/validation.csv) that the report flags: a
# number more than 5 % from the thesis, an effect direction that disagrees, or a value we could
# not compute. Looked up in this order: `cases` (exact case text); for a value we could not
# compute, `missing_patterns`; then `patterns` (shell-style globs, first match wins, in file
# order); then `default`. Rows sharing a text are listed
# together under it. The report prints the text as it is (escaped). Text containing "TODO" is
# shown highlighted: it is a hypothesis, not yet checked.
default: >-
  TODO (lead): not explained yet. Candidate causes to check one by one: the unstated nominal
  load N0 (calibrated on one case only, so every other value is a prediction); the thesis's own
  three fixed passes against our converged solution; the appendix program's departures from the
  printed equations (tyre-moment sign, front camber, rear D0 typo); our reading of the tables.
cases: {}
missing_patterns:
  "*: signs of *": >-
    This region or line does not occur in our results, so it has no signs to compare; see the
    region-table items below for why the τ0 line and region II (and for Motorcycle 1 region III)
    are missing with the default options.
  "*: tau0 line": >-
    'n/a (absent)' is a property of where the τ0 line lies, not a measured disagreement: the
    direction rule compares the two lines' speeds at the radii both cross (line_radii_m, else
    every grid radius both cross), and here one of the two τ0 lines is missing or they share no
    radius. With the default options the base's τ0 line exists only at large radius and high
    speed (see the τ0 row of its region table), and a small change of a parameter can move it
    out of the envelope. The thesis's τ0 line lies at low speed; see the region-table items
    below for why ours does not.
patterns:
  "*: signs of *": >-
    TODO (lead): the signs of δ / τ / ξ in a region or on a line differ from the thesis's where
    our torque has the other sign: with the default options τ stays negative up to the δ0 line
    (see the τ0 item below), so on δ0 and in the regions next to it our τ < 0 where the thesis
    has τ > 0. To be confirmed row by row against the appendix-equations variant.
  "*: tau0 line": >-
    TODO (lead): with the default options our τ0 line lies at large radius and high speed,
    where the thesis's lies at low speed (see the region-table items); the two are not the same
    line, so the direction it moves cannot be compared like for like.
  "Table 4-[46] *, tau0: *": >-
    With the default options (thesis geometry, printed equations) the steering torque stays
    negative below the δ0 line, so the thesis's low-speed τ0 line and region II are missing and
    region I reaches up to δ0. Each of the two other model options brings them back (see the
    region tables of the model-options section): the appendix program's sign of the tyre-moment
    part (SPEC §7), and the exact geometry. The net torque there is a small difference of large
    parts (Chapter 9: normal-force and lateral-force parts nearly cancel), so both the small-angle
    placements of the thesis geometry and the tyre-moment sign can flip it. TODO (lead): decide
    which of the two the thesis's own figures reflect.
  "Table 4-[46] *, II: *": >-
    Region II needs τ > 0 with δ > 0; with the default options the torque stays negative below
    the δ0 line, so region II is empty. It appears with either other model option (see the τ0
    item above and the model-options section).
  "Table 4-[46] *, I: *": >-
    In the thesis region I ends at the τ0 line; with the default options τ stays negative up to
    the δ0 line (see the τ0 item), so region I extends to δ0 and its speed and roll ranges
    differ. The low-speed corner (V min, roll min) depends on the grid: our grid starts at
    φ = 0, the thesis's tables at 0.1°.
  "Table 4-[46] *, III: *": >-
    TODO (lead): region III (counter-steer, τ > 0) needs both δ < 0 and τ > 0; with the default
    options τ > 0 only appears near φ10 at large radius, so region III is smaller or absent
    (the rest of δ < 0 is I''); the δ0 line also lies lower than in the thesis (next item).
  "Table 4-[46] *, delta0: *": >-
    TODO (lead): our δ0 = ξ∞ line lies at a lower speed than the thesis's (compare the rows
    below). δ0 is where the rear slip outgrows the front slip enough to cancel the
    kinematic steer; its speed is set by the front/rear slip balance, i.e. by N0 (calibrated on
    φ10 only), the camber stiffnesses and the front camber β (the appendix feeds φ to the front
    tyre). Not yet checked which one moves it.
  "Table 5-9 *, I': roll *": >-
    Roll convention: the thesis's I' range starts at negative roll (−10°), which only makes
    sense with roll measured from the vertical; following SPEC §3.5 we measure roll from the road
    normal, so our roll ranges on a banked road are offset by the bank angle.
  "Table 5-9 *": >-
    TODO (lead): the banked-road regions inherit the torque question of the flat road (τ0, II,
    III, I'') and the roll convention (roll from the road normal here, apparently from the
    vertical in the thesis), and ξ1 / I' depend on the front/rear slip balance (N0). Not yet
    separated case by case.
  "*: torque": >-
    TODO (lead): the torque direction is the sign of the mean change over all shared valid
    states, where the small negative torques of region I dominate; a change of m_f or of the
    rear mass moves the gravity and centripetal parts in opposite directions, so the sign of
    the net change depends on where it is averaged. To be checked at the thesis's operating
    points.
  "*: steering ratio": >-
    TODO (lead): the ratio direction is the mean change of 1/ξ over all shared valid states;
    the high-speed counter-steer states (ξ < 0) weigh as much as the over-steer ones, while the
    thesis judged from its charts. To be checked region by region.
  "*: xi-infinity line": >-
    TODO (lead): the ξ∞ (δ0) line moves with the front/rear slip balance; see the δ0 item above.
    The line is nearly horizontal here, so a small shift changes its direction verdict.
  "phi10 rider lean *": >-
    TODO (lead): φ10 with the upper body leaned sideways depends on the assumed hip pivot and
    moving fraction (Table 2.1); the thesis gives neither. Leaning in should lower the CoM's
    lateral offset the tyres must carry; our φ10 moves the other way from the thesis's.
  "phi10 *": >-
    TODO (lead): φ10 is the largest roll at R = 10 m before a tyre passes its slip limit; with
    N0 calibrated on Grand King only, every other φ10 is a prediction. Candidate causes of the
    gap: the other machines' load split and tyre size against the shared Table 2-1
    coefficients, and for the EV/hybrids our assumed engine, footboard and trunk data.
