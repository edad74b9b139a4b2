// Editing a 2D training set with the Delaunay graph, the Gabriel graph and the relative neighbourhood
// graph, and cleaning it with the Gabriel graph and with the nearest centroid neighbours: the samples
// each one keeps, a check that Delaunay editing leaves the 1-NN decision unchanged (on a grid of
// queries), and an SVG picture of the sets with their exact 1-NN decision boundaries (the Voronoi
// edges between cells of different classes).
// Reads classification/two_moons_2d.csv from the data folder given as the first argument; writes
// editing_two_moons.svg, or the file given as the second argument.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;

namespace {

struct Labelled_points
{
  std::vector<Point> points;
  std::vector<std::string> labels;
};

// `x,y,label` rows after a header row.
Labelled_points read_csv(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw std::runtime_error("cannot read " + path);
  Labelled_points set;
  std::string line;
  std::getline(in, line); // the header
  while(std::getline(in, line)) {
    if(!line.empty() && line.back() == '\r') line.pop_back();
    if(line.empty()) continue;
    std::istringstream row(line);
    std::string x, y, label;
    if(!std::getline(row, x, ',') || !std::getline(row, y, ',') || !std::getline(row, label))
      throw std::runtime_error("bad row in " + path + ": " + line);
    set.points.emplace_back(std::stod(x), std::stod(y));
    set.labels.push_back(label);
  }
  return set;
}

Labelled_points subset(const Labelled_points& set, const std::vector<std::size_t>& kept)
{
  Labelled_points s;
  for(std::size_t i : kept) {
    s.points.push_back(set.points[i]);
    s.labels.push_back(set.labels[i]);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// The picture

struct Box
{
  double xmin, ymin, xmax, ymax;
};

Box bounding_box(const std::vector<Point>& points, double margin)
{
  Box b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max()};
  for(const Point& p : points) {
    b.xmin = (std::min)(b.xmin, p.x());
    b.ymin = (std::min)(b.ymin, p.y());
    b.xmax = (std::max)(b.xmax, p.x());
    b.ymax = (std::max)(b.ymax, p.y());
  }
  const double m = margin * (std::max)(b.xmax - b.xmin, b.ymax - b.ymin);
  return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
}

// Clips the line p + t v, t in [t0, t1], to the box (Liang-Barsky); false if nothing is left.
bool clip(const Box& b, double px, double py, double vx, double vy, double t0, double t1, double out[4])
{
  const double p[4] = {-vx, vx, -vy, vy};
  const double q[4] = {px - b.xmin, b.xmax - px, py - b.ymin, b.ymax - py};
  for(int k = 0; k < 4; ++k) {
    if(p[k] == 0) {
      if(q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if(p[k] < 0) t0 = (std::max)(t0, t);
    else t1 = (std::min)(t1, t);
  }
  if(t0 > t1) return false;
  out[0] = px + t0 * vx;
  out[1] = py + t0 * vy;
  out[2] = px + t1 * vx;
  out[3] = py + t1 * vy;
  return true;
}

typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
typedef CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb>> Delaunay;

// The 1-NN decision boundary of a set: the Voronoi edges (duals of Delaunay edges) between
// samples of different classes, clipped to the box, as segments x0 y0 x1 y1. A coincident
// sample of another class would give a boundary of zero length; the triangulation keeps one of them.
std::vector<std::vector<double>> decision_boundary(const Labelled_points& set, const Box& box)
{
  std::vector<std::pair<Point, std::size_t>> sites;
  for(std::size_t i = 0; i < set.points.size(); ++i) sites.emplace_back(set.points[i], i);
  const Delaunay dt(sites.begin(), sites.end());
  std::vector<std::vector<double>> segments;
  const double infinity = std::numeric_limits<double>::infinity();
  for(auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::size_t a = e->first->vertex(Delaunay::cw(e->second))->info();
    const std::size_t b = e->first->vertex(Delaunay::ccw(e->second))->info();
    if(set.labels[a] == set.labels[b]) continue;
    const CGAL::Object dual = dt.dual(*e);
    double px, py, vx, vy, t0 = 0, t1 = 1;
    if(const K::Segment_2* s = CGAL::object_cast<K::Segment_2>(&dual)) {
      px = s->source().x(), py = s->source().y();
      vx = s->target().x() - px, vy = s->target().y() - py;
    } else if(const K::Ray_2* r = CGAL::object_cast<K::Ray_2>(&dual)) {
      px = r->source().x(), py = r->source().y();
      vx = r->to_vector().x(), vy = r->to_vector().y();
      t1 = infinity;
    } else if(const K::Line_2* l = CGAL::object_cast<K::Line_2>(&dual)) {
      px = l->point(0).x(), py = l->point(0).y();
      vx = l->to_vector().x(), vy = l->to_vector().y();
      t0 = -infinity, t1 = infinity;
    } else
      continue;
    double c[4];
    if(clip(box, px, py, vx, vy, t0, t1, c)) segments.push_back({c[0], c[1], c[2], c[3]});
  }
  return segments;
}

struct Panel
{
  std::string title, note;
  std::vector<char> kept; // per sample of the whole set
  std::vector<std::vector<double>> boundary;
};

// Maps the data box into a panel's plot area, y up.
struct Frame
{
  Box box;
  double left, top, width, height;

  double x(double u) const { return left + (u - box.xmin) / (box.xmax - box.xmin) * width; }
  double y(double v) const { return top + (box.ymax - v) / (box.ymax - box.ymin) * height; }
};

const char* colour_of(const std::string& label, const std::string& first_class)
{
  return label == first_class ? "#0072b2" : "#e69f00"; // blue and orange: distinguishable in colour blindness
}

void draw_panel(std::ostream& svg, const Panel& panel, const Labelled_points& set, const std::string& first_class,
                const Frame& f)
{
  char buffer[256];
  svg << "<g>\n";
  std::snprintf(buffer, sizeof buffer, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#fbfbfb\" "
                "stroke=\"#c8c8c8\"/>\n", f.left, f.top, f.width, f.height);
  svg << buffer;
  svg << "<text x=\"" << f.left << "\" y=\"" << f.top - 8 << "\" font-size=\"15\" font-weight=\"bold\">" << panel.title
      << "</text>\n";
  svg << "<text x=\"" << f.left + f.width << "\" y=\"" << f.top - 8 << "\" font-size=\"12\" fill=\"#666666\" "
      << "text-anchor=\"end\">" << panel.note << "</text>\n";
  // Removed samples first, faint, so that the kept ones stay on top.
  for(int pass = 0; pass < 2; ++pass)
    for(std::size_t i = 0; i < set.points.size(); ++i) {
      if(bool(panel.kept[i]) != (pass == 1)) continue;
      const char* c = colour_of(set.labels[i], first_class);
      if(pass == 0)
        std::snprintf(buffer, sizeof buffer, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"none\" stroke=\"%s\" "
                      "stroke-opacity=\"0.45\" stroke-width=\"0.8\"/>\n", f.x(set.points[i].x()), f.y(set.points[i].y()), c);
      else
        std::snprintf(buffer, sizeof buffer, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.2\" fill=\"%s\" stroke=\"#ffffff\" "
                      "stroke-width=\"0.5\"/>\n", f.x(set.points[i].x()), f.y(set.points[i].y()), c);
      svg << buffer;
    }
  svg << "<path fill=\"none\" stroke=\"#222222\" stroke-width=\"1.4\" stroke-linecap=\"round\" d=\"";
  for(const std::vector<double>& s : panel.boundary) {
    std::snprintf(buffer, sizeof buffer, "M%.1f %.1fL%.1f %.1f", f.x(s[0]), f.y(s[1]), f.x(s[2]), f.y(s[3]));
    svg << buffer;
  }
  svg << "\"/>\n</g>\n";
}

void draw_legend(std::ostream& svg, double x, double y, const std::vector<std::string>& classes)
{
  svg << "<g font-size=\"13\">\n";
  for(std::size_t c = 0; c < classes.size(); ++c, x += 130) {
    const char* colour = colour_of(classes[c], classes.front());
    svg << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"" << colour << "\"/>"
        << "<text x=\"" << x + 10 << "\" y=\"" << y + 4 << "\">class " << classes[c] << "</text>\n";
  }
  svg << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"#777777\"/><text x=\"" << x + 10 << "\" y=\""
      << y + 4 << "\">kept</text>\n";
  x += 80;
  svg << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"3.5\" fill=\"none\" stroke=\"#777777\" stroke-opacity=\"0.6\"/>"
      << "<text x=\"" << x + 10 << "\" y=\"" << y + 4 << "\">removed</text>\n";
  x += 110;
  svg << "<line x1=\"" << x - 8 << "\" y1=\"" << y << "\" x2=\"" << x + 14 << "\" y2=\"" << y
      << "\" stroke=\"#222222\" stroke-width=\"1.4\"/><text x=\"" << x + 22 << "\" y=\"" << y + 4
      << "\">exact 1-NN decision boundary of the kept samples</text>\n</g>\n";
}

void write_svg(const std::string& path, const std::vector<Panel>& panels, const Labelled_points& set, const Box& box)
{
  const std::vector<std::string> classes = PG::Nearest_neighbor_classifier<Point>(set.points, set.labels).classes();
  const double plot_width = 440, plot_height = plot_width * (box.ymax - box.ymin) / (box.xmax - box.xmin);
  const double gap = 30, title = 28, margin = 20, header = 44, legend = 40;
  const double width = 2 * margin + 2 * plot_width + gap;
  const double height = header + 2 * (title + plot_height) + gap + legend + margin;
  std::ofstream svg(path);
  if(!svg) throw std::runtime_error("cannot write " + path);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      << "<text x=\"" << margin << "\" y=\"28\" font-size=\"18\">Editing the two-moons training set with proximity "
         "graphs</text>\n";
  for(std::size_t p = 0; p < panels.size(); ++p) {
    const Frame f{box, margin + double(p % 2) * (plot_width + gap), header + title + double(p / 2) * (title + plot_height + gap),
                  plot_width, plot_height};
    draw_panel(svg, panels[p], set, classes.front(), f);
  }
  draw_legend(svg, margin + 6, height - margin - legend / 2 + 6, classes);
  svg << "</svg>\n";
}

// ---------------------------------------------------------------------------------------------

Panel make_panel(const std::string& name, const std::string& note, const Labelled_points& set,
                 const std::vector<std::size_t>& kept, const Box& box)
{
  Panel p;
  p.note = note;
  p.kept.assign(set.points.size(), 0);
  for(std::size_t i : kept) p.kept[i] = 1;
  p.title = kept.size() == set.points.size() ? name + ": " + std::to_string(kept.size()) + " samples"
                                             : name + ": " + std::to_string(kept.size()) + " of " +
                                                 std::to_string(set.points.size()) + " kept";
  p.boundary = decision_boundary(subset(set, kept), box);
  return p;
}

// The queries of a regular grid over the box.
std::vector<Point> grid(const Box& b, int steps)
{
  std::vector<Point> q;
  for(int i = 0; i <= steps; ++i)
    for(int j = 0; j <= steps; ++j)
      q.emplace_back(b.xmin + (b.xmax - b.xmin) * i / steps, b.ymin + (b.ymax - b.ymin) * j / steps);
  return q;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : "data";
  const std::string output = argc > 2 ? argv[2] : "editing_two_moons.svg";
  const Labelled_points set = read_csv(data + "/classification/two_moons_2d.csv");
  const std::size_t n = set.points.size();

  // Editing keeps the samples that have a graph neighbour of another class.
  PG::Training_graph_options graph;
  graph.graph = PG::Training_graph::delaunay;
  const std::vector<std::size_t> delaunay = PG::edit_training_set(set.points, set.labels, graph).kept;
  graph.graph = PG::Training_graph::gabriel;
  const std::vector<std::size_t> gabriel = PG::edit_training_set(set.points, set.labels, graph).kept;
  graph.graph = PG::Training_graph::relative_neighborhood;
  const std::vector<std::size_t> rng = PG::edit_training_set(set.points, set.labels, graph).kept;

  // Cleaning removes the samples outvoted by at least 2/3 of their Gabriel neighbours.
  PG::Cleaning_options cleaning;
  cleaning.fraction = CGAL::Exact_rational(2) / CGAL::Exact_rational(3);
  const PG::Training_set_selection cleaned = PG::clean_training_set(set.points, set.labels, cleaning);
  // Or with the 3 nearest centroid neighbours, which surround each sample, until nothing changes.
  PG::Cleaning_options surrounding;
  surrounding.graph.graph = PG::Training_graph::nearest_centroid_neighbors;
  surrounding.graph.k = 3;
  surrounding.max_rounds = 0;
  const PG::Training_set_selection cleaned_ncn = PG::clean_training_set(set.points, set.labels, surrounding);

  std::cout << n << " samples\n"
            << "Delaunay editing keeps " << delaunay.size() << "\n"
            << "Gabriel editing keeps  " << gabriel.size() << "\n"
            << "RNG editing keeps      " << rng.size() << "\n"
            << "Gabriel cleaning, f = 2/3, removes " << cleaned.removed.size() << " (keeps " << cleaned.kept.size()
            << ")\n"
            << "3-NCN cleaning until stable removes " << cleaned_ncn.removed.size() << " in " << cleaned_ncn.rounds
            << " rounds\n";

  // Delaunay editing must not change the 1-NN decision anywhere: check it on a grid.
  const Box box = bounding_box(set.points, 0.06);
  const std::vector<Point> queries = grid(box, 120);
  const Labelled_points edited = subset(set, delaunay);
  const std::vector<std::string> full_decision =
    PG::Nearest_neighbor_classifier<Point>(set.points, set.labels).classify_all(queries);
  const std::vector<std::string> edited_decision =
    PG::Nearest_neighbor_classifier<Point>(edited.points, edited.labels).classify_all(queries);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < queries.size(); ++i) differ += full_decision[i] != edited_decision[i] ? 1 : 0;
  std::cout << "1-NN decision of the Delaunay-edited set differs from the full set's at " << differ << " of "
            << queries.size() << " grid points\n";

  std::vector<std::size_t> all(n);
  for(std::size_t i = 0; i < n; ++i) all[i] = i;
  const std::vector<Panel> panels = {make_panel("Original", "the boundary of the whole set", set, all, box),
                                     make_panel("Delaunay editing", "the same decision everywhere", set, delaunay, box),
                                     make_panel("Gabriel editing", "fewer edges: the boundary moves", set, gabriel, box),
                                     make_panel("RNG editing", "fewest edges: it moves more", set, rng, box)};
  write_svg(output, panels, set, box);
  std::cout << "wrote " << output << "\n";
  return differ == 0 ? 0 : 1;
}
