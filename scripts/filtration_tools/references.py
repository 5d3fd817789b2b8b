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


# --- clean flows (DESIGN 5) -------------------------------------------------------------------

def poiseuille_slot(mu, mean_velocity, length, gap):
    """Plane Poiseuille flow between walls a gap apart: (pressure drop [Pa], centreline velocity).

    dp = 12 mu U L / h^2 and u_max = 1.5 U for the mean velocity U.
    """
    return 12.0 * mu * mean_velocity * length / gap**2, 1.5 * mean_velocity


def darcy_pressure_drop(mu, velocity, length, permeability):
    """Darcy block: dp = mu U L / k, exact."""
    return mu * velocity * length / permeability


def kozeny_carman_permeability(particle_diameter, solid_fraction):
    """k = d^2 (1 - phi)^3 / (180 phi^2)."""
    phi = solid_fraction
    return particle_diameter**2 * (1.0 - phi) ** 3 / (180.0 * phi**2)


def kuwabara_factor(alpha):
    """Ku = -ln(alpha)/2 - 3/4 + alpha - alpha^2/4."""
    return -0.5 * math.log(alpha) - 0.75 + alpha - 0.25 * alpha**2


def kuwabara_pressure_drop(alpha, mu, face_velocity, depth, fibre_diameter):
    """Clean fibrous filter, Kuwabara cell model: dp = 16 alpha mu U L / (Ku d_f^2)."""
    return 16.0 * alpha * mu * face_velocity * depth / (kuwabara_factor(alpha) * fibre_diameter**2)


def davies_pressure_drop(alpha, mu, face_velocity, depth, fibre_diameter):
    """Davies' empirical fit: dp = 64 alpha^1.5 (1 + 56 alpha^3) mu U L / d_f^2."""
    return 64.0 * alpha**1.5 * (1.0 + 56.0 * alpha**3) * mu * face_velocity * depth / fibre_diameter**2


def square_array_cell_side(alpha, fibre_diameter):
    """Side s of the square unit cell holding one fibre at solid fraction alpha: pi d^2/4 = alpha s^2."""
    return fibre_diameter * math.sqrt(math.pi / (4.0 * alpha))


def sangani_acrivos_square_factor(alpha):
    """Square array of cylinders, flow normal to the axes (Sangani & Acrivos 1982, dilute series):
    drag per length F = 4 pi mu U / K with K = -ln(alpha)/2 - 0.738 + alpha - 0.887 alpha^2 + 2.038 alpha^3."""
    return -0.5 * math.log(alpha) - 0.738 + alpha - 0.887 * alpha**2 + 2.038 * alpha**3


def square_array_pressure_drop(alpha, mu, face_velocity, depth, fibre_diameter):
    """Pressure drop of a square fibre array: dp/L = F/s^2 = 16 alpha mu U/(K d_f^2)."""
    return 16.0 * alpha * mu * face_velocity * depth / (sangani_acrivos_square_factor(alpha) * fibre_diameter**2)
