// Tests of the obstacles and worlds: closest points against a second method, the support function, the broad
// phase against brute force, and the YAML world files with every kind of bad input.
#include "TestUtilities.h"

#include "cirrt/collision/World.h"

#include <gtest/gtest.h>

#include <ompl/util/Exception.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>

using cirrt::ConvexObstacle;
using cirrt::World;
using cirrt_test::Vector3;

namespace
{
    /** The closest point of segment [a, b] to x: the projection onto the line, clamped to the segment. */
    Vector3 closestOnSegment(const Vector3 &x, const Vector3 &a, const Vector3 &b)
    {
        const Vector3 ab = b - a;
        const double length2 = ab.squaredNorm();
        if (length2 == 0.0)
            return a;
        return a + ab * std::clamp((x - a).dot(ab) / length2, 0.0, 1.0);
    }

    /** The closest point of triangle (a, b, c) to x, as the solution of the quadratic program min |x - p|^2 over
        p = a + u (b - a) + v (c - a), u, v >= 0, u + v <= 1, by its active sets: the unconstrained minimiser (the
        projection onto the plane, from the 2x2 normal equations) if it is feasible, else (the objective is convex)
        the best of the three edges. Not the library's method (Ericson's Voronoi regions), which it checks. */
    Vector3 closestOnTriangleByActiveSets(const Vector3 &x, const Vector3 &a, const Vector3 &b, const Vector3 &c)
    {
        const Vector3 ab = b - a, ac = c - a, ax = x - a;
        const double g11 = ab.dot(ab), g12 = ab.dot(ac), g22 = ac.dot(ac);
        const double det = g11 * g22 - g12 * g12;
        if (det > 1e-14 * g11 * g22)
        {
            const double r1 = ab.dot(ax), r2 = ac.dot(ax);
            const double u = (g22 * r1 - g12 * r2) / det, v = (g11 * r2 - g12 * r1) / det;
            if (u >= 0.0 && v >= 0.0 && u + v <= 1.0)
                return a + u * ab + v * ac;
        }
        Vector3 best = closestOnSegment(x, a, b);
        for (const Vector3 &q : {closestOnSegment(x, b, c), closestOnSegment(x, c, a)})
            if ((x - q).squaredNorm() < (x - best).squaredNorm())
                best = q;
        return best;
    }
}  // namespace

namespace cirrt_test
{
    /** Signed distance from x to a hull by its triangles: outside, the nearest of the triangles' closest points (by
        the active-set QP above); inside, minus the distance to the nearest triangle's plane (each plane from its
        triangle's corners, oriented away from the mean of the vertices). A second method beside FCL's GJK and the
        library's fallback; it depends on the library only through the triangle list. */
    double distanceByTriangles(const ConvexObstacle &o, const Vector3 &x)
    {
        const auto &v = o.getVertices();
        Vector3 mean = Vector3::Zero();
        for (const auto &p : v)
            mean += p;
        mean /= static_cast<double>(v.size());
        double plane = -std::numeric_limits<double>::infinity();
        for (const auto &t : o.getTriangles())
        {
            Vector3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
            if (n.dot(mean - v[t[0]]) > 0.0)
                n = -n;
            plane = std::max(plane, n.dot(x - v[t[0]]));
        }
        if (plane <= 0.0)
            return plane;
        double best = std::numeric_limits<double>::infinity();
        for (const auto &t : o.getTriangles())
            best = std::min(best, (x - closestOnTriangleByActiveSets(x, v[t[0]], v[t[1]], v[t[2]])).norm());
        return best;
    }
}  // namespace cirrt_test

TEST(ConvexObstacle, HullOfABoxMatchesTheBox)
{
    // The same rotated box as an analytic box and as the hull of its corners (closest points by FCL's GJK).
    const ConvexObstacle box = ConvexObstacle::box("b", Vector3(1, 2, 3), Vector3(2, 1, 0.5), Vector3(0.3, -0.2, 0.9));
    const ConvexObstacle hull = ConvexObstacle::hull("h", box.getVertices());
    EXPECT_EQ(hull.getVertices().size(), 8u);
    EXPECT_EQ(hull.getTriangles().size(), 12u);
    std::mt19937_64 rng(51);
    for (int i = 0; i < 5000; ++i)
    {
        const Vector3 x = Vector3(1, 2, 3) + cirrt_test::uniformVector(rng, 3);
        const auto a = box.closestPoint(x);
        const auto b = hull.closestPoint(x);
        EXPECT_NEAR(a.distance, b.distance, 1e-6);
        EXPECT_NEAR(a.distance, cirrt_test::distanceByTriangles(hull, x), 1e-12);
        EXPECT_LT((a.point - b.point).norm(), 1e-5);
        EXPECT_LT((a.normal - b.normal).norm(), 1e-5);
        EXPECT_NEAR(a.normal.norm(), 1.0, 1e-12);
        EXPECT_NEAR(cirrt_test::distanceByTriangles(hull, a.point), 0.0, 1e-12);  // on the surface
        if (a.distance > 0)
        {
            EXPECT_LT((x - a.point - a.distance * a.normal).norm(), 1e-12);
        }
        const Vector3 n = cirrt_test::uniformVector(rng, 1).normalized();
        EXPECT_NEAR(box.support(n), hull.support(n), 1e-12);
    }
}

TEST(ConvexObstacle, SphereClosestPointAndSupport)
{
    const ConvexObstacle s = ConvexObstacle::sphere("s", Vector3(1, 0, 0), 0.5);
    auto p = s.closestPoint(Vector3(3, 0, 0));
    EXPECT_DOUBLE_EQ(p.distance, 1.5);
    EXPECT_EQ(p.point, Vector3(1.5, 0, 0));
    EXPECT_EQ(p.normal, Vector3(1, 0, 0));
    p = s.closestPoint(Vector3(1.1, 0.1, 0));
    EXPECT_NEAR(p.distance, std::sqrt(0.02) - 0.5, 1e-15);  // inside: minus the depth
    EXPECT_NEAR((p.point - Vector3(1, 0, 0)).norm(), 0.5, 1e-15);
    EXPECT_LT((p.normal - Vector3(1, 1, 0).normalized()).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(s.support(Vector3(0, 1, 0)), 0.5);
    EXPECT_DOUBLE_EQ(s.support(Vector3(-1, 0, 0)), -0.5);
    EXPECT_TRUE(s.contains(Vector3(1.7, 0, 0), 0.25));
    EXPECT_FALSE(s.contains(Vector3(1.8, 0, 0), 0.25));
}

TEST(ConvexObstacle, RandomHullsAgreeWithTriangles)
{
    std::mt19937_64 rng(52);
    for (int k = 0; k < 50; ++k)
    {
        std::vector<Vector3> vertices;
        const int n = 4 + k % 20;
        for (int i = 0; i < n; ++i)
            vertices.push_back(cirrt_test::uniformVector(rng, 1));
        const ConvexObstacle hull = ConvexObstacle::hull("h", vertices);
        // the triangles (distanceByTriangles' only input from the library) bound the hull of the input points: a
        // closed surface (each edge in two triangles) with every input point on the inner side of every triangle
        std::map<std::pair<int, int>, int> edges;
        const auto &v = hull.getVertices();
        for (const auto &t : hull.getTriangles())
        {
            for (int e = 0; e < 3; ++e)
                ++edges[std::minmax(t[e], t[(e + 1) % 3])];
            const Vector3 normal = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
            double lo = 0.0, hi = 0.0;
            for (const auto &q : vertices)
            {
                lo = std::min(lo, normal.dot(q - v[t[0]]));
                hi = std::max(hi, normal.dot(q - v[t[0]]));
            }
            EXPECT_LT(std::min(-lo, hi), 1e-12) << "hull " << k << ": input points on both sides of a triangle";
        }
        for (const auto &[edge, count] : edges)
            EXPECT_EQ(count, 2) << "hull " << k << ": edge " << edge.first << "-" << edge.second;
        for (int i = 0; i < 200; ++i)
        {
            const Vector3 x = cirrt_test::uniformVector(rng, 2);
            const auto p = hull.closestPoint(x);
            EXPECT_NEAR(p.distance, cirrt_test::distanceByTriangles(hull, x), 1e-6);
            const Vector3 d = cirrt_test::uniformVector(rng, 1);
            double h = -1e300;
            for (const auto &v : vertices)
                h = std::max(h, d.dot(v));
            EXPECT_NEAR(hull.support(d), h, 1e-12);  // interior input points do not change the support
        }
    }
}

TEST(ConvexObstacle, HullClosestPointWhereGjkStopsShort)
{
    // A hull and a point for which FCL's libccd GJK (point as a sphere of radius 0) returns 0.59 m instead of
    // 0.093 m: the support-function check detects it and the exact triangle search answers.
    const std::vector<Vector3> vertices = {Vector3(-1.3643018773403814, -2.0626096930115438, 2.3789914426364018),
                                           Vector3(-1.4665704459453661, -2.0437281061803922, 2.5870118207897672),
                                           Vector3(-1.3333278442809431, -2.3333155355950348, 2.6721862052350112),
                                           Vector3(-1.3882249787810346, -2.7007593527561506, 2.1721101814909769),
                                           Vector3(-1.9272651245369528, -2.6649937283125094, 2.4122212168710271),
                                           Vector3(-1.9076728081367225, -2.3485389162631627, 2.6417371069892779),
                                           Vector3(-1.9303881404414247, -2.5046245791140875, 2.4728469975939493),
                                           Vector3(-1.9276212035382874, -2.2154026014618511, 2.0970204986433738),
                                           Vector3(-1.5318335457609142, -2.3121647340772098, 2.0872353162115016),
                                           Vector3(-1.4490113121229533, -2.2637743243830952, 2.1632102694193436),
                                           Vector3(-1.4527139083099141, -2.4303370441197125, 2.7125326726962196),
                                           Vector3(-1.6685768042990183, -2.2104549878934767, 2.6806598146142808),
                                           Vector3(-1.6083905161319492, -2.7116315579223813, 2.249090021009533),
                                           Vector3(-1.4962202323047937, -2.0444929464031913, 2.6375012661188375),
                                           Vector3(-1.7837561365357111, -2.6248570929384147, 2.2424302313385041),
                                           Vector3(-1.7103702881761618, -2.0623145647871675, 2.4122341761416188),
                                           Vector3(-1.6201902064087927, -2.1386102715282536, 2.1698753957478547),
                                           Vector3(-1.499563180172562, -2.2613752852438576, 2.1044492241610664)};
    const Vector3 x(-1.9194408663403197, -2.2563145080109832, 2.6868778136764302);
    const ConvexObstacle hull = ConvexObstacle::hull("h", vertices);
    const auto p = hull.closestPoint(x);
    EXPECT_NEAR(p.distance, cirrt_test::distanceByTriangles(hull, x), 1e-12);
    EXPECT_NEAR(p.distance, 0.093055, 1e-6);
}

TEST(ConvexObstacle, HullFallbackAgreesWithTheQuadraticProgram)
{
    // Hulls and points (found by a random search with the library's triangle fallback broken) for which FCL's GJK
    // stops short and the library searches its triangles: the distance against the active-set QP's, to round-off.
    // Cases 0, 1 and 3 fail if the fallback's face-interior point is wrong, 2, 4 and 5 if its edge points are (an
    // edge is in two triangles and the library takes the nearest: one wrong edge branch alone can be masked).
    struct Case
    {
        std::vector<Vector3> vertices;
        Vector3 x;
    };
    const std::vector<Case> cases = {
        {{Vector3(0.84138084221740117, -2.6613436372531294, 1.4227084019641532),
              Vector3(1.5117568898455329, -2.0075619074693574, -0.01563252793643477),
              Vector3(0.34671063273027336, -2.4684645654597812, 0.80935408614402737),
              Vector3(1.3859899356436391, -3.0996397067893993, 0.1336799570953292),
              Vector3(1.2290350534959393, -2.5474750978264078, 0.56089682432068655),
              Vector3(0.45825799341127904, -1.5809612639594839, -0.097444388490296019),
              Vector3(1.3790456028296327, -2.7910779743396299, 1.1638483668730082),
              Vector3(0.65095962313774014, -1.9248718547968562, 1.5197555964681406),
              Vector3(1.2926835034890696, -1.2817135271210711, -0.32487978215556557),
              Vector3(2.1485471186583807, -2.376018186138817, 0.10266311535658335),
              Vector3(0.35689556400784372, -2.7217535438035774, 1.3737095204459868),
              Vector3(1.246301810356953, -3.1858627613741524, 0.12830182157246106),
              Vector3(1.9482138520489056, -2.9258407567864531, 1.2460197400721562)},
         Vector3(2.276818816427852, -2.5418522068931768, -0.77846783670744135)},
        {{Vector3(-2.0502200860904871, -2.5565254747077022, -0.0023465781814377973),
              Vector3(-1.5959693152751508, -3.1859095648019577, -0.93236444763957271),
              Vector3(-1.94568082463518, -3.036583369931475, -0.56937138043826307),
              Vector3(-1.016841112851872, -2.9503524301723871, -1.190325970091398),
              Vector3(-1.5143226218131525, -2.179980069267236, -1.1433628855323401),
              Vector3(-1.7121032955903719, -1.857653623995988, 0.5749307717320169),
              Vector3(-1.9970436734850665, -3.0836832288500347, -1.044333465017548),
              Vector3(-1.0200981070543755, -3.3904596188981859, -0.52634011652051349),
              Vector3(-1.7982381946076735, -3.1612281033521175, 0.34053168672611034),
              Vector3(-0.94131743686446745, -2.5802416416211522, 0.36498792651110934),
              Vector3(-2.5658771560107501, -3.318247932222663, 0.39920969934622663),
              Vector3(-1.0927859179558157, -3.3172401184848068, -0.098728757605976991),
              Vector3(-2.499299312837612, -2.2202906445273927, -0.10225646947029632)},
         Vector3(-2.3128039231195245, -4.1187650146309061, -0.94024058125678023)},
        {{Vector3(1.6916294695825873, -1.0680734089895476, -2.7055988308838161),
              Vector3(2.1345903028610831, -1.2561105976546529, -2.9344357115007913),
              Vector3(1.6769443243497237, -1.1246268284561027, -2.8293183712801864),
              Vector3(1.6253682139161711, -0.95083504100778882, -2.9283987303166743),
              Vector3(1.829510515278904, -1.0614324160058497, -2.5495487086825492),
              Vector3(1.7656854861481894, -0.78352155891419506, -2.6743458950805654),
              Vector3(1.8261764800000555, -0.81478594506617563, -2.845528803065871),
              Vector3(1.8461037308576569, -1.0023630289506618, -2.5810480168654801),
              Vector3(1.8078997491022226, -1.1909662749024676, -3.0006775808392692),
              Vector3(1.9040490912314767, -0.86524280927309782, -2.4622404171052628),
              Vector3(1.5756101469801715, -0.7758534275632456, -2.522287849444802),
              Vector3(1.5952976865305482, -1.0733881118748672, -2.8893260006315851),
              Vector3(1.900120365718482, -1.1937781135703913, -2.822408068663584),
              Vector3(2.0077576032855822, -1.0690357404461646, -2.5670556823066071),
              Vector3(2.0848504617813446, -1.2406437002520638, -2.7828996160335664),
              Vector3(1.7793925876126091, -0.76694053418399255, -2.9405163788890123),
              Vector3(1.9736935964750102, -1.2418093021553875, -2.7396889455903799),
              Vector3(1.9786837093237732, -1.1334393171020827, -2.9336395908692805),
              Vector3(1.8102030056263509, -0.8009716858868281, -2.6789348588735633)},
         Vector3(2.1660104073566186, -0.032692553551487702, -2.8891397447059832)},
        {{Vector3(-0.85612242976884323, 2.0243692929973292, 2.5867004600387165),
              Vector3(-1.4850466915762559, 2.8363788354085147, 1.2052424862923765),
              Vector3(-0.42071768848562496, 3.1004072551600235, 1.0039569555842902),
              Vector3(-1.6869078163359519, 2.0264620946360967, 1.6502530747529225),
              Vector3(-1.0068940909124897, 2.6654224224636156, 2.1315794215485133),
              Vector3(-0.92707040375766625, 3.290962609593068, 1.4469466956369454),
              Vector3(-2.2272939599351202, 2.6590189361203165, 1.8842906616911126),
              Vector3(-1.1440926357930474, 3.0252243398216567, 2.7511402693171547),
              Vector3(-0.44604733832909393, 2.9535793733620546, 0.77727309822588642),
              Vector3(-0.80619071644264717, 2.1138843879639757, 0.61829821198555179),
              Vector3(-0.94648474004320726, 2.0472582101078722, 1.9136010295388441),
              Vector3(-0.77351086472752617, 3.5848832662947707, 1.0701895800082344),
              Vector3(-1.5760937605420049, 2.2064043682809862, 2.3767190205862709),
              Vector3(-0.9337463488214337, 3.4026499197976348, 1.590679348837698),
              Vector3(-1.4991591148422367, 2.7310594023054451, 0.63464948770468799),
              Vector3(-0.68279873114084721, 1.9128938305695349, 1.9942706339306491),
              Vector3(-0.77117031965845673, 3.8008941081975118, 1.936549819099789),
              Vector3(-1.4045313204481771, 3.2785354572670364, 0.66418069484658693),
              Vector3(-1.7829487658144894, 2.5837027703472355, 2.7671194356460473),
              Vector3(-2.0577234097757358, 2.6811097032363955, 2.1291613564343601),
              Vector3(-1.0648112986330225, 2.7048567746302736, 2.580447212053492),
              Vector3(-1.6838964109948655, 2.1014424529961113, 0.74910146472612082),
              Vector3(-0.44797381462973651, 2.9206146815449534, 0.63449297320181186),
              Vector3(-1.0619260358105289, 2.2904688030518261, 1.7818099046440303),
              Vector3(-1.7762035270301437, 2.0191386649743785, 2.4828874540951089),
              Vector3(-1.8434156601951082, 2.8874196843873401, 2.6197721819704292),
              Vector3(-0.69852938968492873, 3.7988283093406494, 1.0124565555346727),
              Vector3(-0.30573790876131368, 3.3690362365617887, 1.3829898562486438)},
         Vector3(-1.8335577432805721, 2.2964624792257435, 0.63075319251160233)},
        {{Vector3(-2.2093079132895532, 3.2732470506805837, 1.7080495211393771),
              Vector3(-1.913739716079548, 2.4539521837157769, 2.1386940790351847),
              Vector3(-2.0287370780417504, 2.860111826830174, 2.3111486659913876),
              Vector3(-2.1148061323495266, 2.453339654215636, 1.843227522597672),
              Vector3(-2.741479624672746, 3.6412626164785573, 1.9323779802633205),
              Vector3(-1.9626684803296168, 3.2406947527043046, 1.7227138021137991),
              Vector3(-2.1122297463710042, 3.2716819451140058, 1.582787615120312),
              Vector3(-2.7188544795550502, 2.9828407891813491, 2.0397236575967446),
              Vector3(-2.540185723257967, 3.5412415119669642, 1.7233088250118509),
              Vector3(-2.0343632523049235, 3.1164839841334735, 2.0137803711328708)},
         Vector3(-1.1296727032004825, 2.7693917291102186, 1.3237271695267394)},
        {{Vector3(-2.790816696090594, 1.0842078998060452, -2.3995441009569518),
              Vector3(-2.5399939628529848, 1.4254603098654723, -2.3970307714040437),
              Vector3(-2.4540704504395592, 1.1735346261376634, -2.6868986577652216),
              Vector3(-2.7093774190265125, 1.5767452737581968, -2.3226831184164296),
              Vector3(-2.5170332291640625, 1.0386802751149653, -2.818745743561935),
              Vector3(-2.3421875094492703, 1.4936678325999797, -2.3711125605993497),
              Vector3(-2.320016199560198, 1.1865152533624839, -2.860011685613816),
              Vector3(-2.3575126419036883, 1.3623303155847752, -2.3443106394956756),
              Vector3(-2.6213895471508226, 1.2367013521417964, -2.3375890081803408),
              Vector3(-2.6903967801481059, 1.113340421486321, -2.7645450642766294),
              Vector3(-2.4514031781776859, 1.5140281194422807, -2.7466122012407981),
              Vector3(-2.2882077188913619, 1.2539551316127535, -2.3067826717858049),
              Vector3(-2.5017285687795345, 1.4360077715463908, -2.5109277170866919),
              Vector3(-2.3427251190949647, 1.5109486913813284, -2.3561181582549913),
              Vector3(-2.566860402387686, 1.1324761099572653, -2.5044292293919157)},
         Vector3(-3.1768077656813594, 1.6991496690278023, -3.2933056585033835)},
    };
    for (std::size_t k = 0; k < cases.size(); ++k)
    {
        const ConvexObstacle hull = ConvexObstacle::hull("h", cases[k].vertices);
        const auto p = hull.closestPoint(cases[k].x);
        EXPECT_NEAR(p.distance, cirrt_test::distanceByTriangles(hull, cases[k].x), 1e-12) << "case " << k;
    }
}

TEST(ConvexObstacle, RejectsBadShapes)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ConvexObstacle::box("b", Vector3::Zero(), Vector3(1, 0, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::box("b", Vector3::Zero(), Vector3(1, -1, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::box("b", Vector3(nan, 0, 0), Vector3(1, 1, 1)), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::sphere("s", Vector3::Zero(), 0.0), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::hull("h", {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)}), ompl::Exception);
    EXPECT_THROW(ConvexObstacle::hull("h", {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0)}),
                 ompl::Exception);  // coplanar
}

TEST(World, BroadPhaseFindsExactlyTheOverlappingBoxes)
{
    World world;
    std::mt19937_64 rng(53);
    std::uniform_real_distribution<double> size(0.1, 2.0);
    for (int i = 0; i < 500; ++i)
        world.addObstacle(ConvexObstacle::box("b" + std::to_string(i), cirrt_test::uniformVector(rng, 10),
                                              Vector3(size(rng), size(rng), size(rng)),
                                              cirrt_test::uniformVector(rng, 3)));
    for (int q = 0; q < 500; ++q)
    {
        const Vector3 c = cirrt_test::uniformVector(rng, 10);
        const Eigen::AlignedBox3d query(c, c + Vector3(size(rng), size(rng), size(rng)));
        std::vector<std::size_t> found;
        world.queryBox(query, found);
        std::set<std::size_t> expected;
        for (std::size_t i = 0; i < world.getObstacleCount(); ++i)
            if (world.getObstacle(i).getBoundingBox().intersects(query))
                expected.insert(i);
        const std::set<std::size_t> got(found.begin(), found.end());
        EXPECT_EQ(got, expected);
        EXPECT_EQ(got.size(), found.size());  // each once
    }
}

TEST(World, ParsesTheDocumentedSchema)
{
    const auto world = World::parse(R"(
bounds: {min: [0, 0, -1], max: [6, 6, 1]}
obstacles:
  - name: back_wall
    box: {center: [0.25, 2.0, 0.0], size: [0.5, 2.0, 2.0], rpy: [0, 0, 0]}
  - sphere: {center: [3, 4, 0], radius: 0.5}
  - convex: {vertices: [[0,0,0], [1,0,0], [0,1,0], [0,0,1]]}
)",
                                    "inline.yaml");
    ASSERT_EQ(world->getObstacleCount(), 3u);
    EXPECT_EQ(world->getObstacle(0).getName(), "back_wall");
    EXPECT_EQ(world->getObstacle(1).getName(), "obstacle_1");
    EXPECT_EQ(world->getObstacle(2).getName(), "obstacle_2");
    EXPECT_EQ(world->getObstacle(0).getShape(), ConvexObstacle::Shape::Box);
    EXPECT_EQ(world->getObstacle(1).getShape(), ConvexObstacle::Shape::Sphere);
    EXPECT_EQ(world->getObstacle(2).getShape(), ConvexObstacle::Shape::Hull);
    ASSERT_TRUE(world->getBounds().has_value());
    EXPECT_EQ(world->getBounds()->min(), Vector3(0, 0, -1));
    EXPECT_TRUE(world->getObstacle(0).contains(Vector3(0.3, 2.5, 0.9), 0.0));
    EXPECT_FALSE(world->getObstacle(0).contains(Vector3(0.6, 2.5, 0.9), 0.0));
    const auto empty = World::parse("obstacles: []", "empty.yaml");
    EXPECT_EQ(empty->getObstacleCount(), 0u);
    EXPECT_FALSE(empty->getBounds().has_value());
}

TEST(World, LoadsAFile)
{
    const std::string path = ::testing::TempDir() + "/cirrt_world_test." + std::to_string(getpid()) + ".yaml";
    {
        std::ofstream out(path);
        out << "obstacles:\n  - sphere: {center: [0, 0, 0], radius: 1}\n";
    }
    EXPECT_EQ(World::load(path)->getObstacleCount(), 1u);
    try
    {
        World::load(path + ".missing");
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find(".missing"), std::string::npos) << e.what();
    }
}

namespace
{
    struct BadWorld
    {
        const char *yaml;
        std::vector<std::string> mustMention;
    };
}  // namespace

TEST(World, BadFilesNameFileObstacleAndKey)
{
    const std::vector<BadWorld> cases = {
        {"obstacles:\n  - box: {size: [1, 1, 1]}\n", {"bad.yaml", "obstacle 0", "box.center", "missing"}},
        {"obstacles:\n  - sphere: {center: [0, 0, 0], radius: 1}\n  - box: {center: [0, 0, 0], size: [1, x, 1]}\n",
         {"bad.yaml", "obstacle 1", "box.size[1]", "'x'"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 0, 1]}\n", {"obstacle 0", "box.size[1]", "positive"}},
        {"obstacles:\n  - box: {center: [0, 0], size: [1, 1, 1]}\n", {"obstacle 0", "box.center", "3 numbers"}},
        {"obstacles:\n  - sphere: {center: [0, 0, 0], radius: -2}\n", {"obstacle 0", "sphere.radius", "positive"}},
        {"obstacles:\n  - sphere: {center: [0, .nan, 0], radius: 1}\n", {"obstacle 0", "sphere.center[1]", "finite"}},
        {"obstacles:\n  - name: tri\n    convex: {vertices: [[0,0,0], [1,0,0], [0,1,0]]}\n",
         {"obstacle 0 (tri)", "convex.vertices", "at least 4"}},
        {"obstacles:\n  - convex: {vertices: [[0,0,0], [1,0,0], [0,1,0], [1,1,0]]}\n",
         {"obstacle 0", "convex.vertices", "coplanar"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1], colour: red}\n",
         {"obstacle 0", "box.colour", "unknown"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    sphere: {center: [0, 0, 0], radius: 1}\n",
         {"obstacle 0", "more than one shape"}},
        {"obstacles:\n  - name: nothing\n", {"obstacle 0 (nothing)", "missing"}},
        {"obstacles: {box: 1}\n", {"bad.yaml", "obstacles", "list"}},
        {"bounds: {min: [0, 0, 0], max: [1, 0, 1]}\n", {"bad.yaml", "bounds", "axis 1"}},
        {"bounds: {min: [0, 0, 0]}\n", {"bad.yaml", "bounds.max", "missing"}},
        {"obstacles: [\n", {"bad.yaml", "line", "YAML"}},
        {"- 1\n- 2\n", {"bad.yaml", "map"}},
        // keys that are not plain names, and keys given twice
        {"[1]: 2\n", {"bad.yaml", "key", "a list"}},
        {"bounds: {? [x] : 1}\n", {"bad.yaml", "bounds.", "key", "a list"}},
        {"obstacles:\n  - box: {? {a: 1} : 1, center: [0, 0, 0], size: [1, 1, 1]}\n",
         {"bad.yaml", "obstacle 0", "box.", "a map"}},
        {"obstacles:\n  - {? [a] : 1, box: {center: [0, 0, 0], size: [1, 1, 1]}}\n",
         {"bad.yaml", "obstacle 0", "key", "a list"}},
        {"obstacles:\n  - {name: a, name: b, box: {center: [0, 0, 0], size: [1, 1, 1]}}\n",
         {"bad.yaml", "obstacle 0", "name", "twice"}},
        {"obstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, 1], center: [1, 1, 1]}\n",
         {"bad.yaml", "obstacle 0", "box.center", "twice"}},
        {"bounds: {min: [0, 0, 0], max: [1, 1, 1]}\nbounds: {min: [0, 0, 0], max: [2, 2, 2]}\n",
         {"bad.yaml", "bounds", "twice"}},
    };
    for (const auto &c : cases)
    {
        try
        {
            World::parse(c.yaml, "bad.yaml");
            ADD_FAILURE() << "accepted:\n" << c.yaml;
        }
        catch (const ompl::Exception &e)
        {
            for (const auto &word : c.mustMention)
                EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
                    << "'" << word << "' not in: " << e.what() << "\nfor:\n"
                    << c.yaml;
        }
    }
}

TEST(World, YamlAnchorsNullsAndNumberForms)
{
    // an anchored size used again by an alias; numbers written as YAML allows; a null obstacle list is none
    const auto world = World::parse("obstacles:\n"
                                    "  - box: {center: [1e0, -0.5, +2], size: &cube [0.5, .5, 5e-1]}\n"
                                    "  - box: {center: [3, 0, 0], size: *cube}\n",
                                    "anchors.yaml");
    ASSERT_EQ(world->getObstacleCount(), 2u);
    EXPECT_TRUE(world->getObstacle(0).getCenter().isApprox(Eigen::Vector3d(1, -0.5, 2)));
    EXPECT_TRUE(world->getObstacle(1).getHalfExtents().isApprox(Eigen::Vector3d::Constant(0.25)));
    EXPECT_EQ(World::parse("obstacles: ~\n", "null.yaml")->getObstacleCount(), 0u);
    EXPECT_THROW(World::parse("", "empty.yaml"), ompl::Exception);  // a world file is a map
    try
    {
        World::parse("obstacles:\n  - box: {center: [0, 0, 0], size: *nowhere}\n", "alias.yaml");
        FAIL() << "an alias without its anchor was accepted";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("alias.yaml: line 2"), std::string::npos) << e.what();
    }
}
