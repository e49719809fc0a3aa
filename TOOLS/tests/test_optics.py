"""Light at the photocell: beams, acceptance, distance, reflections, room light."""

import math
import random

import pytest

from labbench.adcard import AdCard, AdCardParams
from labbench.optics import (FixedTransducer, LedParams, Optics, ReceiverParams, RoomParams,
                             cos_power_for_half_angle, led_cluster, unit)
from labbench.photocell import Photocell, PhotocellParams
from labbench.pose import HandPose

ALL_LIT = (True,) * 4
LED1 = (True, False, False, False)

# The point: 15 in ahead of the origin at shoulder height, its LEDs looking back along -X.
POINT = (15.0, 0.0, 7.68)
FIXED = FixedTransducer(point=POINT, axis=(-1.0, 0.0, 0.0), up=(0.0, 0.0, 1.0))


class Hand:
    """A hand held wherever the test puts it."""

    def __init__(self, tip=(5.0, 0.0, 7.68), axis=(1.0, 0.0, 0.0)):
        self.tip, self.axis = tip, unit(axis)

    def __call__(self, t):
        return HandPose(t=t, joints=(0.0,) * 5, grip=0.0, tip=self.tip, axis=self.axis,
                        up=(0.0, 0.0, 1.0))


def make_optics(hand, leds=None, room=None, receiver=None, hand_carries="cell", seed=0):
    leds = leds or LedParams(intensity_spread=0.0, splay_deg=0.0, cluster_radius_in=0.0)
    room = room or RoomParams(ambient_lux=0.0, table_reflectance=0.0)
    return Optics(leds, room, receiver or ReceiverParams(), FIXED, hand_carries, hand,
                  random.Random(seed))


def led_only_lux(optics, t=1.0):
    """Illuminance from the LEDs alone (room light subtracted)."""
    optics.set_leds(LED1, 0.5)
    lit = optics.illuminance(t)
    optics.set_leds((False,) * 4, t + 0.5)
    return lit - optics.illuminance(t + 0.6)


def test_reading_rises_as_the_cell_turns_to_face_a_lit_led():
    hand = Hand()
    optics = make_optics(hand, room=RoomParams(ambient_lux=2.0, table_reflectance=0.0))
    optics.set_leds(ALL_LIT, 0.0)
    readings = []
    for degrees in (60, 40, 20, 10, 0):
        a = math.radians(degrees)
        hand.axis = (math.cos(a), math.sin(a), 0.0)
        readings.append(optics.illuminance(1.0))
    assert readings == sorted(readings)
    assert readings[-1] > 3 * readings[0]


def test_led_beam_falls_off_as_cos_m():
    """Cell on a circle around the LED, always facing it: E ~ cos^m(phi)."""
    hand = Hand()
    optics = make_optics(hand)
    m = cos_power_for_half_angle(optics.leds.half_angle_deg)
    d = 10.0
    on_axis = None
    for degrees in (0, 10, 20, 30):
        phi = math.radians(degrees)
        hand.tip = (POINT[0] - d * math.cos(phi), d * math.sin(phi), POINT[2])
        hand.axis = unit((POINT[0] - hand.tip[0], -hand.tip[1], 0.0))
        lux = led_only_lux(optics)
        on_axis = on_axis or lux
        assert lux / on_axis == pytest.approx(math.cos(phi) ** m, rel=1e-6)
    # At the half angle the beam has halved.
    phi = math.radians(optics.leds.half_angle_deg)
    hand.tip = (POINT[0] - d * math.cos(phi), d * math.sin(phi), POINT[2])
    hand.axis = unit((POINT[0] - hand.tip[0], -hand.tip[1], 0.0))
    assert led_only_lux(optics) / on_axis == pytest.approx(0.5, rel=1e-6)


def test_receiver_acceptance_is_cos_n_and_blind_behind():
    hand = Hand(tip=(5.0, 0.0, 7.68))
    optics = make_optics(hand, receiver=ReceiverParams(acceptance_n=3.0))
    straight = led_only_lux(optics)
    hand.axis = unit((math.cos(0.5), math.sin(0.5), 0.0))
    assert led_only_lux(optics) / straight == pytest.approx(math.cos(0.5) ** 3, rel=1e-6)
    hand.axis = (-1.0, 0.0, 0.0)
    assert led_only_lux(optics) == 0.0


def test_inverse_square_far_away_softened_close_up():
    hand = Hand()
    optics = make_optics(hand)
    hand.tip = (POINT[0] - 8.0, 0.0, POINT[2])
    near = led_only_lux(optics)
    hand.tip = (POINT[0] - 16.0, 0.0, POINT[2])
    far = led_only_lux(optics)
    assert near / far == pytest.approx(4.0, rel=0.01)
    hand.tip = (POINT[0] - 0.001, 0.0, POINT[2])
    touching = led_only_lux(optics)
    assert math.isfinite(touching) and touching < near * 64 ** 2


def test_table_reflection_is_a_weaker_mirror_image():
    """A cell looking down at the table sees LED 1's image: exactly what a cell
    at its own mirror image (below the table) would see of the LED itself,
    times the table's reflectance."""
    image = (POINT[0], POINT[1], -POINT[2])
    tip = (POINT[0] - 10.0, 0.0, 2.0)
    axis = unit(tuple(i - h for i, h in zip(image, tip)))
    shiny = led_only_lux(make_optics(Hand(tip, axis), room=RoomParams(
        ambient_lux=0.0, table_reflectance=0.3)))
    matte = led_only_lux(make_optics(Hand(tip, axis)))   # the LED itself, seen obliquely
    from_image = shiny - matte
    mirrored_tip = (tip[0], tip[1], -tip[2])
    mirrored_axis = (axis[0], axis[1], -axis[2])
    direct = led_only_lux(make_optics(Hand(mirrored_tip, mirrored_axis)))
    assert 0.0 < from_image < direct
    assert from_image == pytest.approx(0.3 * direct, rel=1e-9)


def test_side_wall_makes_a_false_peak_beside_the_true_one():
    hand = Hand(tip=(4.0, 1.5, 7.68))
    room = RoomParams(ambient_lux=0.0, table_reflectance=0.0, side_wall_reflectance=0.4,
                      side_wall_offset_in=3.0)
    # A cell in a long tube (narrow acceptance) resolves the two sources.
    optics = make_optics(hand, room=room, receiver=ReceiverParams(acceptance_n=60.0))
    optics.set_leds(ALL_LIT, 0.0)
    # Sweep the cell's direction across the scene: two peaks, the true one brighter.
    angles = [tenth / 10.0 for tenth in range(-400, 401)]
    sweep = []
    for degrees in angles:
        a = math.radians(degrees)
        hand.axis = (math.cos(a), math.sin(a), 0.0)
        sweep.append(optics.illuminance(1.0))
    peaks = [i for i in range(1, len(sweep) - 1)
             if sweep[i] > sweep[i - 1] and sweep[i] >= sweep[i + 1]]
    assert len(peaks) == 2
    true_peak, false_peak = sorted(peaks, key=lambda i: -sweep[i])
    toward_led = math.degrees(math.atan2(-1.5, 11.0))
    toward_image = math.degrees(math.atan2(4.5, 11.0))       # the image sits at y = 6
    assert abs(angles[true_peak] - toward_led) < 1.0
    assert abs(angles[false_peak] - toward_image) < 1.0
    assert sweep[false_peak] < 0.5 * sweep[true_peak]


def test_dead_led_and_led_history():
    hand = Hand()
    optics = make_optics(hand)
    optics.set_leds(LED1, 1.0)
    assert optics.illuminance(1.5) > 0.0
    optics.kill_led(1, 2.0)
    assert optics.illuminance(2.5) == 0.0
    assert optics.lit_at(2.5) == LED1             # still driven, but dark
    assert optics.edges(0.0, 3.0) == [1.0, 2.0]


def test_edges_list_switches_lamps_and_deaths_inside_the_interval_in_order():
    optics = make_optics(Hand())
    optics.add_room_light(40.0, 4.0)
    optics.kill_led(2, 3.0)
    optics.kill_led(2, 5.0)                       # already dead at 3: no new edge
    for t in (1.0, 2.5, 6.0):
        optics.set_leds(LED1, t)
    optics.add_room_light(10.0, 2.0)
    assert optics.edges(0.0, 10.0) == [1.0, 2.0, 2.5, 3.0, 4.0, 6.0]
    assert optics.edges(2.0, 4.0) == [2.5, 3.0]   # open at both ends
    assert optics.edges(2.6, 2.9) == []
    assert optics.edges(6.0, 9.0) == []           # after every switch: the common case
    assert optics.edges(3.5, 9.0) == [4.0, 6.0]


def test_cluster_geometry_led_one_on_top_led_two_left():
    leds = led_cluster((0.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0),
                       LedParams(cluster_radius_in=0.2, splay_deg=5.0))
    (p1, a1), (p2, a2), (p3, a3), (p4, a4) = leds
    assert p1[2] == pytest.approx(0.2) and p3[2] == pytest.approx(-0.2)
    # Seen from the arm (looking along +X), left is +Y.
    assert p2[1] == pytest.approx(0.2) and p4[1] == pytest.approx(-0.2)
    assert a1[2] > 0.0 and a2[1] > 0.0            # tilted outward


def test_leds_on_the_hand_cell_at_the_point():
    hand = Hand(tip=(5.0, 0.0, 7.68), axis=(1.0, 0.0, 0.0))
    optics = make_optics(hand, hand_carries="leds")
    facing = led_only_lux(optics)
    hand.axis = unit((math.cos(0.6), math.sin(0.6), 0.0))
    assert 0.0 < led_only_lux(optics) < facing


def ambient_readings(flicker_depth):
    """Converter readings, LEDs dark, every 0.7 ms for 50 ms of a flickering room."""
    hand = Hand(axis=(0.0, 0.0, 1.0))
    room = RoomParams(ambient_lux=40.0, flicker_depth=flicker_depth, table_reflectance=0.0)
    optics = make_optics(hand, room=room)
    cell = Photocell(PhotocellParams(noise_fraction=0.0), optics.illuminance, random.Random(1),
                     optics.edges)
    card = AdCard(AdCardParams(noise_lsb=0.0), lambda ch, t: cell.voltage(t), random.Random(2))
    card.inp(770, 0.0)
    readings = []
    t = 1.0
    while t < 1.05:
        card.inp(770, t)
        readings.append(256 * card.inp(771, t + 1e-4) + card.inp(770, t + 1e-4))
        t += 0.0007
    return readings


def test_room_flicker_visible_with_leds_off():
    steady = ambient_readings(0.0)
    flicker = ambient_readings(0.3)
    assert max(steady) - min(steady) <= 2
    assert max(flicker) - min(flicker) >= 8


def test_the_moving_clusters_sources_are_the_clusters_and_its_images_to_the_last_bit():
    """With the LEDs on the hand the optics build the cluster and its mirror
    images at every reading, written out for speed: the numbers must be
    those of led_cluster and the mirrors' own image methods."""
    rng = random.Random(5)
    room = RoomParams(table_reflectance=0.05, side_wall_reflectance=0.3, side_wall_offset_in=2.0)
    optics = make_optics(Hand(), leds=LedParams(), room=room, hand_carries="leds", seed=3)
    assert len(optics.mirrors) == 2
    for _ in range(300):
        centre = (rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-2, 25))
        axis = unit((rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)))
        up_hint = unit((rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)))
        for hint in (up_hint, axis):        # a hint along the axis takes the fallback
            expected = optics._sources(led_cluster(centre, axis, hint, optics.leds))
            assert optics._moving_sources(centre, axis, hint) == expected
