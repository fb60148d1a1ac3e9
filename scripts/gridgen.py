"""Grids with obstacles for the mission generators: k x k cells, about 10%
blocked, the free cells kept connected."""


def obstacles(k, rng):
    """(cells, blocked, free) of a k x k grid, free cells connected."""
    cells = [(x, y) for y in range(k) for x in range(k)]
    while True:
        blocked = set(rng.sample(cells, k * k // 10))
        free = [c for c in cells if c not in blocked]
        seen, stack = {free[0]}, [free[0]]
        while stack:
            x, y = stack.pop()
            for d in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                n = (x + d[0], y + d[1])
                if n in free and n not in seen:
                    seen.add(n)
                    stack.append(n)
        if len(seen) == len(free):
            return cells, blocked, free
