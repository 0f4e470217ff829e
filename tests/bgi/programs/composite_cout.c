// Composite 2D transformation (a .c file written as C++: iostream.h and cout, as Turbo C++
// allowed): translate, rotate and scale matrices multiplied into one, applied to a triangle;
// the matrix is printed with cout.
#include <iostream.h>
#include <iomanip.h>
#include <graphics.h>
#include <conio.h>
#include <math.h>

class Matrix {
public:
    float m[3][3];
    Matrix() { identity(); }
    void identity()
    {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                m[i][j] = i == j;
    }
    Matrix operator*(Matrix &b)
    {
        Matrix c;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                c.m[i][j] = 0;
                for (int k = 0; k < 3; k++)
                    c.m[i][j] += m[i][k] * b.m[k][j];
            }
        return c;
    }
};

Matrix translate(float tx, float ty)
{
    Matrix t;
    t.m[2][0] = tx;
    t.m[2][1] = ty;
    return t;
}

Matrix rotate(float degrees)
{
    Matrix r;
    float a = degrees * M_PI / 180;
    r.m[0][0] = cos(a); r.m[0][1] = -sin(a);
    r.m[1][0] = sin(a); r.m[1][1] = cos(a);
    return r;
}

Matrix scale(float sx, float sy)
{
    Matrix s;
    s.m[0][0] = sx;
    s.m[1][1] = sy;
    return s;
}

void draw(float p[3][2], Matrix &t, int color)
{
    int q[8];
    for (int i = 0; i < 3; i++) {
        float x = p[i][0] * t.m[0][0] + p[i][1] * t.m[1][0] + t.m[2][0];
        float y = p[i][0] * t.m[0][1] + p[i][1] * t.m[1][1] + t.m[2][1];
        q[2 * i] = (int)floor(x + 0.5);
        q[2 * i + 1] = (int)floor(y + 0.5);
    }
    q[6] = q[0];
    q[7] = q[1];
    setcolor(color);
    drawpoly(4, q);
}

void main()
{
    int gd = DETECT, gm;
    float tri[3][2] = { { 0, 0 }, { 100, 0 }, { 50, -80 } };
    Matrix a = translate(-50, 40), b = rotate(45), c = scale(1.5, 1.5), d = translate(320, 240);
    Matrix ab = a * b, abc = ab * c, all = abc * d;
    Matrix place = translate(100, 150);

    cout << "Composite matrix:" << endl;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            cout << setw(10) << setprecision(4) << all.m[i][j];
        cout << endl;
    }
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    draw(tri, place, WHITE);
    draw(tri, all, LIGHTGREEN);
    outtextxy(10, 10, "Composite: translate, rotate 45, scale 1.5, translate");
    getch();
    closegraph();
}
