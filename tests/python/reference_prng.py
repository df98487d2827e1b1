"""quadcore's generator written again from the algorithms' papers (not from the Rust code), for
the tests that check the sensor's noise and the random scenario's draw independently:
xoshiro256** 1.0 seeded by four SplitMix64 outputs, a uniform deviate the top 53 bits in [0, 1)."""

M64 = (1 << 64) - 1


def splitmix64(state: int):
    while True:
        state = (state + 0x9E3779B97F4A7C15) & M64
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
        yield z ^ (z >> 31)


def rotl(x: int, k: int) -> int:
    return ((x << k) | (x >> (64 - k))) & M64


def uniforms(seed: int):
    """Uniform deviates in [0, 1) of the 64-bit ``seed``."""
    sm = splitmix64(seed)
    s = [next(sm) for _ in range(4)]
    while True:
        result = (rotl((s[1] * 5) & M64, 7) * 9) & M64
        t = (s[1] << 17) & M64
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        yield (result >> 11) * 2.0 ** -53
