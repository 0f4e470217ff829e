/* a header of the program: found in any case, prepared too (CRLF here) */
class Point {
public:
    int x, y;
    Point(int a, int b) { x = a; y = b; }
};
inline int area(Point &p) { return p.x * p.y; }
