# The core module: angles in degrees, exact at the simple angles.
report sin(30), cos(60), sin(90), cos(90), sin(180), cos(180), sin(-90), tan(45) == sin(45) / cos(45)
# expect: 0.5
# expect: 0.5
# expect: 1
# expect: 0
# expect: 0
# expect: -1
# expect: -1
# expect: true
report asin(1), acos(0), atan2(1, 1), degrees(pi), radians(180) == pi
# expect: 90
# expect: 90
# expect: 45
# expect: 180
# expect: true
report sqrt(16), abs(-2.5), floor(2.7), ceil(2.1), round(2.5), round(-2.5), pow(2, 10), clamp(5, 0, 3)
# expect: 4
# expect: 2.5
# expect: 2
# expect: 3
# expect: 3
# expect: -3
# expect: 1024
# expect: 3
report min(3, 1, 2), max([4, 8, 1]), lerp(0, 10, 0.25), lerp((0, 0), (2, 4), 0.5)
# expect: 1
# expect: 8
# expect: 2.5
# expect: (1, 2)
report dot((1, 2, 3), (4, 5, 6)), cross((1, 0, 0), (0, 1, 0)), length((3, 4)), normalize((0, 0, 5)), distance((1, 1), (4, 5))
# expect: 32
# expect: (0, 0, 1)
# expect: 5
# expect: (0, 0, 1)
# expect: 5
report len([1, 2]), len("abc"), len((1, 2, 3)), range(3), range(2, 5), range(0, 1, 0.25), linspace(0, 1, 3)
# expect: 2
# expect: 3
# expect: 3
# expect: [0, 1, 2]
# expect: [2, 3, 4]
# expect: [0, 0.25, 0.5, 0.75]
# expect: [0, 0.5, 1]
report sum([1, 2, 3.5]), reverse([1, 2, 3]), sort([3, 1, 2]), sort(["b", "a"]), str(1.5), str("s"), has({a = 1}, "a")
# expect: 6.5
# expect: [3, 2, 1]
# expect: [1, 2, 3]
# expect: ["a", "b"]
# expect: "1.5"
# expect: "s"
# expect: true
