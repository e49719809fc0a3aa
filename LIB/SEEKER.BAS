' SEEKER.BAS - the arithmetic of the search: where along a sweep each
' reading was taken, where a sweep's peak lies, whether a sweep has gone
' past its peak, which steps in its readings are room light, and the part
' of the reach shell the point can be on.
'
' Uses: none
'
' No robot, no card and no screen here: everything is a pure function of
' its arguments, written in the dialect QBasic 1.1 and QB64 share, so that
' TESTS/TSEEKER.BAS runs under both.  SWEEP.BAS does the moving and
' sensing and calls these.
'
' A sweep is one straight move in joint space from a start pose to an end
' pose, with the photoresistor read continuously while the arm moves.  Its
' readings are kept in a SINGLE array, index 1 to n, in the order taken.
' Each reading is the mean of a block of conversions lasting one period of
' the room lights' flicker, so flicker averages out of every reading.

DECLARE FUNCTION SkArcSin! (s!)
DECLARE FUNCTION SkCellSlope! (share!)
DECLARE FUNCTION SkClamp! (x!, lo!, hi!)
DECLARE FUNCTION SkDetrendedPeak% (values!(), first%, last%, halfWidth%, smooth%, maxStep!, height!)
DECLARE FUNCTION SkEndPeak% (values!(), first%, last%, edge%, span%, least!, fromStart%, rise!)
DECLARE FUNCTION SkIsStep% (values!(), k%, jump!, minJump!)
DECLARE SUB SkLargestRise (values!(), first%, last%, top!, floorBefore!)
DECLARE FUNCTION SkLowestElevation! (reach!, minHeight!, shoulderHeight!)
DECLARE FUNCTION SkPeakIndex! (values!(), first%, last%, halfWidth%)
DECLARE FUNCTION SkPeakPassed% (top!, floorBefore!, latest!, minRise!, dropShare!)
DECLARE FUNCTION SkProminentPeak% (values!(), first%, last%, prominence!)
DECLARE FUNCTION SkReadingFraction! (k%, n%, blockSec!, leadSec!, tailSec!)
DECLARE SUB SkRemoveSteps (values!(), first%, last%, minJump!, steps%)
DECLARE FUNCTION SkSightElevation! (across!, up!, pitch!, reach!)
DECLARE FUNCTION SkSmoothed! (values!(), first%, last%, k%, halfWidth%)
DECLARE FUNCTION SkSplitShare! (baseSteps&, otherSteps&, slowRate!, fastRate!, extraSec!)
DECLARE FUNCTION SkTrendHeight! (values!(), k%, halfWidth%, smooth%)

CONST SKPI = 3.141592653589793#
' Readings apart that SkDetrendedPeak% and SkRemoveSteps compare when
' looking for a step: a lamp switched on lifts the cell within about this
' many (its rise time, 15-40 ms, is a few readings); drift and the LEDs'
' broad bump do not.  A reading lasts one flicker period, and the sweep's
' loop about 1 ms more on the bench's PC (a little more or less on a slower
' or faster one), so 10 readings are about 0.09 s.  (It was 12 while a
' reading lasted only four fifths of a period; 12 whole ones took steep
' stretches of the LEDs' bump on the 13 in shell for lamps.)
CONST SKSTEPSPAN = 10

' The arcsine, which QBasic lacks, in degrees.  |s!| is clamped to 1.
FUNCTION SkArcSin! (s!)
    DIM c!
    c! = SkClamp!(s!, -1, 1)
    IF ABS(c!) >= 1 THEN
        SkArcSin! = 90 * SGN(c!)
    ELSE
        SkArcSin! = ATN(c! / SQR(1 - c! * c!)) * 180 / SKPI
    END IF
END FUNCTION

' How far a reading moves for a given ratio of light, against how far it
' moves at half the supply: 1 there and below, less above.  The cell feeds
' the input from the supply, with a load resistor to ground (Appendix C:
' no light gives zero volts), so the input is share! = Rload / (Rload +
' Rcell) of the supply, and a ratio of light moves it in proportion to
' share! * (1 - share!).  Once bright light has taken the cell's resistance
' far below the load's, the LEDs' whole bump is a few counts.
FUNCTION SkCellSlope! (share!)
    DIM s!
    s! = SkClamp!(share!, .5, 1)
    SkCellSlope! = 4 * s! * (1 - s!)
END FUNCTION

' x! kept within lo! to hi!.
FUNCTION SkClamp! (x!, lo!, hi!)
    IF x! < lo! THEN
        SkClamp! = lo!
    ELSEIF x! > hi! THEN
        SkClamp! = hi!
    ELSE
        SkClamp! = x!
    END IF
END FUNCTION

' The largest rise of readings first% to last% above an earlier one: the
' reading top! that stands most above the lowest reading before it,
' floorBefore! (the first such reading if two rise as much).  A series
' that only falls has top! = floorBefore! = its first reading.  SwMove%
' keeps the same figures as a sweep's readings come in.
SUB SkLargestRise (values!(), first%, last%, top!, floorBefore!)
    DIM k%, lowest!
    lowest! = values!(first%)
    top! = values!(first%)
    floorBefore! = values!(first%)
    FOR k% = first% + 1 TO last%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        IF values!(k%) - lowest! > top! - floorBefore! THEN
            top! = values!(k%)
            floorBefore! = lowest!
        END IF
    NEXT k%
END SUB

' The elevation (degrees, about the shoulder) below which a point on the
' shell of radius reach! would be less than minHeight! above the table.
FUNCTION SkLowestElevation! (reach!, minHeight!, shoulderHeight!)
    SkLowestElevation! = SkArcSin!((minHeight! - shoulderHeight!) / reach!)
END FUNCTION

' The reading that stands highest above the straight line through the
' readings halfWidth% before and after it (all three smoothed over
' smooth% neighbours each side); that height is returned in height!.  It
' finds a broad, faint bump riding on room light that drifts steadily up
' or down, where SkProminentPeak% sees only the drift.  A window holding
' a step, or within SKSTEPSPAN readings of one (two readings SKSTEPSPAN
' apart differing by more than maxStep!: a lamp switched on, whose slow
' tail follows), is passed over, since a step's middle also stands above
' the line.  Returns first% with height! = 0 when no window fits.
FUNCTION SkDetrendedPeak% (values!(), first%, last%, halfWidth%, smooth%, maxStep!, height!)
    DIM k%, best%, h!, total#, reach%
    DIM sums#(first% - 1 TO last%), steps%(first% - 1 TO last% + SKSTEPSPAN)
    best% = first%
    height! = 0
    SkDetrendedPeak% = first%
    IF last% - first% < 2 * (halfWidth% + smooth%) OR halfWidth% <= SKSTEPSPAN THEN EXIT FUNCTION
    ' Running sums: of the readings (for the smoothed values) and of the
    ' steps found so far (for "no step in this window"; a true comparison
    ' is -1 in BASIC, so subtracting it counts a step).  The count runs
    ' on unchanged past the last reading, where the step test of a window
    ' near the end of the series would look.
    FOR k% = first% TO first% + SKSTEPSPAN - 1
        total# = total# + values!(k%)
        sums#(k%) = total#
    NEXT k%
    FOR k% = first% + SKSTEPSPAN TO last%
        total# = total# + values!(k%)
        sums#(k%) = total#
        steps%(k%) = steps%(k% - 1) - (ABS(values!(k%) - values!(k% - SKSTEPSPAN)) > maxStep!)
    NEXT k%
    FOR k% = last% + 1 TO last% + SKSTEPSPAN
        steps%(k%) = steps%(last%)
    NEXT k%
    ' Reading j%'s smoothed value is (sums#(j% + smooth%) - sums#(j% -
    ' smooth% - 1)) / (2 * smooth% + 1).  The window at k% reaches reach%
    ' readings either side of it, and its step test SKSTEPSPAN further.
    reach% = halfWidth% + smooth%
    FOR k% = first% + reach% TO last% - reach%
        IF steps%(k% + reach% + SKSTEPSPAN) = steps%(k% - reach% - 1) THEN
            h! = (2 * (sums#(k% + smooth%) - sums#(k% - smooth% - 1)) - (sums#(k% - halfWidth% + smooth%) - sums#(k% - reach% - 1)) - (sums#(k% + reach%) - sums#(k% + halfWidth% - smooth% - 1))) / (2 * (2 * smooth% + 1))
            IF h! > height! THEN
                height! = h!
                best% = k%
            END IF
        END IF
    NEXT k%
    SkDetrendedPeak% = best%
END FUNCTION

' The height SkDetrendedPeak% measures at reading k% alone: reading k%
' above the straight line through the readings halfWidth% before and
' after it, all three averaged over smooth% neighbours each side.  For a
' sweep still being read (SwTrendPassed%), where the running sums of the
' whole sweep would cost too much at every segment.  The readings k% -
' halfWidth% - smooth% to k% + halfWidth% + smooth% must exist.
FUNCTION SkTrendHeight! (values!(), k%, halfWidth%, smooth%)
    DIM j%, centre!, before!, after!
    FOR j% = -smooth% TO smooth%
        centre! = centre! + values!(k% + j%)
        before! = before! + values!(k% - halfWidth% + j%)
        after! = after! + values!(k% + halfWidth% + j%)
    NEXT j%
    SkTrendHeight! = (2 * centre! - before! - after!) / (2 * (2 * smooth% + 1))
END FUNCTION

' Light rising steeply to an end of a series that ends before it falls:
' the highest of readings first% to last%, when it lies within edge%
' readings of the last one (or, with fromStart%, of the first one) and
' stands at least least! above the lowest of the span% readings before
' it (after it, at the start).  Returns its index, with that rise in
' rise!; 0 when there is none.  Light that only slopes gently rises by
' less over span% readings, however far it goes in all.
FUNCTION SkEndPeak% (values!(), first%, last%, edge%, span%, least!, fromStart%, rise!)
    DIM k%, top%, from%, upTo%, lowest!
    SkEndPeak% = 0
    rise! = 0
    top% = first%
    FOR k% = first% + 1 TO last%
        IF values!(k%) > values!(top%) THEN top% = k%
    NEXT k%
    IF top% > last% - edge% THEN
        from% = top% - span%
        upTo% = top% - 1
    ELSEIF top% < first% + edge% AND fromStart% THEN
        from% = top% + 1
        upTo% = top% + span%
    ELSE
        EXIT FUNCTION
    END IF
    IF from% < first% THEN from% = first%
    IF upTo% > last% THEN upTo% = last%
    lowest! = values!(top%)
    FOR k% = from% TO upTo%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
    NEXT k%
    IF values!(top%) - lowest! < least! THEN EXIT FUNCTION
    rise! = values!(top%) - lowest!
    SkEndPeak% = top%
END FUNCTION

' Where readings first% to last% peak, as a fractional index.  The
' readings are first smoothed over 2 * halfWidth% + 1 neighbours (noise
' would otherwise pick a random sample near the top); the highest smoothed
' reading and its two neighbours are then fitted with a parabola, whose
' vertex lies between samples.  On a plateau (a clipped converter) the
' middle of the plateau is taken.
FUNCTION SkPeakIndex! (values!(), first%, last%, halfWidth%)
    DIM k%, best%, bestEnd%, top!, v!, left!, right!, mid!, curve!, shift!
    best% = first%
    top! = SkSmoothed!(values!(), first%, last%, first%, halfWidth%)
    bestEnd% = first%
    FOR k% = first% + 1 TO last%
        v! = SkSmoothed!(values!(), first%, last%, k%, halfWidth%)
        IF v! > top! THEN
            top! = v!
            best% = k%
            bestEnd% = k%
        ELSEIF v! = top! AND bestEnd% = k% - 1 THEN
            bestEnd% = k%
        END IF
    NEXT k%
    IF bestEnd% > best% THEN
        SkPeakIndex! = (best% + bestEnd%) / 2
        EXIT FUNCTION
    END IF
    IF best% = first% OR best% = last% THEN
        SkPeakIndex! = best%
        EXIT FUNCTION
    END IF
    left! = SkSmoothed!(values!(), first%, last%, best% - 1, halfWidth%)
    mid! = top!
    right! = SkSmoothed!(values!(), first%, last%, best% + 1, halfWidth%)
    curve! = left! - 2 * mid! + right!
    shift! = 0
    IF curve! < 0 THEN shift! = SkClamp!(.5 * (left! - right!) / curve!, -.5, .5)
    SkPeakIndex! = best% + shift!
END FUNCTION

' True once a sweep has clearly gone past a peak: the readings rose by at
' least minRise! from the lowest one before the top (floorBefore!) to the
' top, and the latest one has fallen back by dropShare! (0 to 1) of that
' rise.  The sweep keeps top!, floorBefore! and latest! up to date as it
' reads, so that this test costs nothing however long the sweep; it is
' used to end a sweep early instead of running on to the end of its range.
FUNCTION SkPeakPassed% (top!, floorBefore!, latest!, minRise!, dropShare!)
    DIM rise!
    rise! = top! - floorBefore!
    SkPeakPassed% = 0
    IF rise! >= minRise! THEN
        IF latest! <= top! - dropShare! * rise! THEN SkPeakPassed% = -1
    END IF
END FUNCTION

' The reading that stands out most: the one whose smaller drop, to the
' lowest reading before it and to the lowest after it, is largest (that
' drop is returned in prominence!).  A light seen in passing rises and
' falls again; room light that grows steadily as the hand turns towards
' the ceiling lamps only rises, so its highest reading, at the end of the
' sweep, has no drop after it and no prominence.  Returns first% with
' prominence! = 0 when no reading stands out at all.
FUNCTION SkProminentPeak% (values!(), first%, last%, prominence!)
    DIM k%, best%, low%, lowest!, drop!, lateBest%, late!
    ' Every reading up to the lowest of all has that one after it, so its
    ' smaller drop is the one to the lowest reading before it; every
    ' reading past it, the one to the lowest after it.  So after a pass
    ' that finds the lowest reading, one runs forward to it and one back
    ' to it from the end, each keeping its own lowest so far.  Of readings
    ' that stand out equally the first is taken: the backward pass keeps
    ' the last it meets (>=), and the forward pass wins a tie.
    low% = first%
    FOR k% = first% + 1 TO last%
        IF values!(k%) < values!(low%) THEN low% = k%
    NEXT k%
    best% = first%
    prominence! = 0
    lowest! = values!(first%)
    FOR k% = first% + 1 TO low%
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        drop! = values!(k%) - lowest!
        IF drop! > prominence! THEN
            prominence! = drop!
            best% = k%
        END IF
    NEXT k%
    late! = 0
    lowest! = values!(last%)
    FOR k% = last% - 1 TO low% + 1 STEP -1
        IF values!(k%) < lowest! THEN lowest! = values!(k%)
        drop! = values!(k%) - lowest!
        IF drop! >= late! THEN
            late! = drop!
            lateBest% = k%
        END IF
    NEXT k%
    IF late! > prominence! THEN
        prominence! = late!
        best% = lateBest%
    END IF
    SkProminentPeak% = best%
END FUNCTION

' Where along its move (0 = start pose, 1 = end pose) the arm was when
' the light of reading k% of n% reached the cell.  Reading k% is the mean
' of block k%, each blockSec! long, the first starting when the command
' was sent.  The arm starts moving leadSec! after that (the command's
' characters on the line, the controller's parsing, plus the cell's lag,
' which makes every reading show the light of a moment earlier) and has
' stopped tailSec! before the last block ends (the acknowledgment's
' characters).  The controller ramps its speed up and down symmetrically,
' so a linear map is exact at mid-move, where the search puts its peaks.
FUNCTION SkReadingFraction! (k%, n%, blockSec!, leadSec!, tailSec!)
    DIM moving!
    moving! = n% * blockSec! - leadSec! - tailSec!
    IF moving! <= 0 THEN
        SkReadingFraction! = 1
        EXIT FUNCTION
    END IF
    SkReadingFraction! = SkClamp!(((k% - .5) * blockSec! - leadSec!) / moving!, 0, 1)
END FUNCTION

' True when the rise jump! across the SKSTEPSPAN readings up to reading
' k% is a step of room light (SkRemoveSteps): the readings are flat over
' the 2 * SKSTEPSPAN before it and over the 2 * SKSTEPSPAN that start
' SKSTEPSPAN after it (past the slow tail of the cell's rise), changing by
' at most a quarter of the rise, and the level 2 * SKSTEPSPAN after it
' stands more than minJump! above the level before (a spike that falls
' back does not).  Needs readings k% - 3 * SKSTEPSPAN to k% + 3 * SKSTEPSPAN.
FUNCTION SkIsStep% (values!(), k%, jump!, minJump!)
    DIM before!, after!, moved!
    before! = values!(k% - SKSTEPSPAN) - values!(k% - 3 * SKSTEPSPAN)
    after! = values!(k% + 3 * SKSTEPSPAN) - values!(k% + SKSTEPSPAN)
    moved! = values!(k% + 2 * SKSTEPSPAN) - values!(k% - SKSTEPSPAN)
    SkIsStep% = ABS(before!) <= jump! / 4 AND ABS(after!) <= jump! / 4 AND moved! > minJump!
END FUNCTION

' Takes the steps of room light out of readings first% to last%, so that a
' lamp switched on during a sweep does not stand out as a peak.  A step is
' a rise of more than minJump! across SKSTEPSPAN readings with flat
' readings on either side (SkIsStep%).  The cell follows more light within
' a few readings, so a lamp switched on makes one, though the last fifth
' or so of the rise (on the worn bench's aged cell) comes over the next
' SKSTEPSPAN or two.  The LEDs' bump rises and falls over many readings
' (any short stretch of a flank has the slope going on before it or after
' it), and less light fades out as slowly as the cell forgets it, so
' neither makes one; only rises are looked at.  Of the positions along a
' step, the one with the largest rise is taken.  The step's height is the
' change from the reading before the jump to the one 2 * SKSTEPSPAN after
' it, slow tail included; the readings in between are set to the level
' before, and every later reading is lowered by the height.  steps% counts
' the steps.
SUB SkRemoveSteps (values!(), first%, last%, minJump!, steps%)
    DIM k%, best%, j%, jump!, bestJump!, height!, settled%, lastK%
    steps% = 0
    lastK% = last% - 3 * SKSTEPSPAN
    k% = first% + 3 * SKSTEPSPAN
    DO
        ' On to the next rise of more than minJump!.
        FOR j% = k% TO lastK%
            IF values!(j%) - values!(j% - SKSTEPSPAN) > minJump! THEN EXIT FOR
        NEXT j%
        IF j% > lastK% THEN EXIT DO
        ' The positions with a large rise run together: of those that
        ' are steps, the largest rise spans the whole of it.
        k% = j%
        best% = 0
        bestJump! = 0
        DO WHILE k% <= lastK%
            jump! = values!(k%) - values!(k% - SKSTEPSPAN)
            IF jump! <= minJump! THEN EXIT DO
            IF jump! > bestJump! THEN
                IF SkIsStep%(values!(), k%, jump!, minJump!) THEN
                    best% = k%
                    bestJump! = jump!
                END IF
            END IF
            k% = k% + 1
        LOOP
        IF best% > 0 THEN
            settled% = best% + 2 * SKSTEPSPAN
            height! = values!(settled%) - values!(best% - SKSTEPSPAN)
            FOR j% = best% - SKSTEPSPAN + 1 TO settled% - 1
                values!(j%) = values!(best% - SKSTEPSPAN)
            NEXT j%
            FOR j% = settled% TO last%
                values!(j%) = values!(j%) - height!
            NEXT j%
            steps% = steps% + 1
            k% = settled%
        END IF
        k% = k% + 1
    LOOP
END SUB

' Where a line of sight leaves the shell of radius reach! about the
' shoulder: its elevation there, in degrees.  The line starts across!
' inches out from the base axis and up! inches above the shoulder (a
' point inside the shell, in the arm's vertical plane) and climbs at
' pitch! degrees.  Beyond straight up or down it returns +-90.
FUNCTION SkSightElevation! (across!, up!, pitch!, reach!)
    DIM c#, s#, b#, q#, u#, outAcross#, outUp#
    c# = COS(pitch! * SKPI / 180)
    s# = SIN(pitch! * SKPI / 180)
    ' The distance u# along the line to the shell solves
    ' (across + u c)^2 + (up + u s)^2 = reach^2.
    b# = across! * c# + up! * s#
    q# = b# * b# - (CDBL(across!) * across! + CDBL(up!) * up! - CDBL(reach!) * reach!)
    IF q# < 0 THEN q# = 0
    u# = -b# + SQR(q#)
    outAcross# = across! + u# * c#
    outUp# = up! + u# * s#
    IF outAcross# <= 0 THEN
        SkSightElevation! = 90 * SGN(outUp#)
    ELSE
        SkSightElevation! = ATN(outUp# / outAcross#) * 180 / SKPI
    END IF
END FUNCTION

' Mean of the readings within halfWidth% of index k%, staying inside
' first% to last% (the window shrinks at the ends).
FUNCTION SkSmoothed! (values!(), first%, last%, k%, halfWidth%)
    DIM lo%, hi%, j%, total!
    lo% = k% - halfWidth%
    hi% = k% + halfWidth%
    IF lo% < first% THEN lo% = first%
    IF hi% > last% THEN hi% = last%
    FOR j% = lo% TO hi%
        total! = total! + values!(j%)
    NEXT j%
    SkSmoothed! = total! / (hi% - lo% + 1)
END FUNCTION

' A move whose base turns baseSteps& half-steps while the other joints
' move at most otherSteps&.  One @STEP runs every motor at one rate, the
' slowest joint's no-slip rate slowRate! (half-steps/s): with a load in
' the hand a lift is slow, and the base then turns slowly all the way.
' Two @STEPs, base and lift together until the lift is done and then the
' base alone at fastRate!, take otherSteps& / slowRate! + the rest /
' fastRate! + extraSec! (the second command and its start).  Returns the
' share of the base's turn for the first @STEP, otherSteps& / baseSteps&,
' when two are quicker, else 1 (one @STEP; also when nothing but the base
' moves, whose own rate is then the move's).
FUNCTION SkSplitShare! (baseSteps&, otherSteps&, slowRate!, fastRate!, extraSec!)
    DIM oneSec!, twoSec!
    SkSplitShare! = 1
    IF baseSteps& <= otherSteps& OR otherSteps& <= 0 OR slowRate! <= 0 OR fastRate! <= slowRate! THEN EXIT FUNCTION
    oneSec! = baseSteps& / slowRate!
    twoSec! = otherSteps& / slowRate! + (baseSteps& - otherSteps&) / fastRate! + extraSec!
    IF twoSec! < oneSec! THEN SkSplitShare! = otherSteps& / baseSteps&
END FUNCTION
