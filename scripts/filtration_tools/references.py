"""Analytic references: the one place shared by tests, validation and reports (DESIGN 5)."""
import math


def straight_line_capture_fraction(fibre_radius, particle_radius, release_half_width):
    """Fraction of particles on straight paths that touch a cylinder (no fluid, no inertia effect).

    Centres are released uniformly over |y| <= release_half_width; a centre passing within
    a + r_p of the fibre axis touches it, so the fraction is (a + r_p) / release_half_width.
    """
    return min(1.0, (fibre_radius + particle_radius) / release_half_width)


def binomial_stderr(p, n):
    """Standard error of a captured fraction p measured on n independent particles."""
    return math.sqrt(max(p * (1.0 - p), 0.0) / n) if n > 0 else float("inf")
